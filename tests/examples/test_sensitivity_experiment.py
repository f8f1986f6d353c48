"""Section 4.1.1: a wrong controller μ is a named failure of the run, the estimated μ succeeds."""

from __future__ import annotations

import pytest
import sensitivity_experiment


def test_mu_under_estimated_by_72_percent_keeps_the_object_from_pivoting(tmp_path) -> None:
    """Too much force (f_nP = k_s f_t / μ, 3.54): the run names the failure; the estimated μ pivots."""
    m = sensitivity_experiment.main(tmp_path, ["pa_correct_mu", "pa_mu_under_72"])
    under, correct = m["pa_mu_under_72"], m["pa_correct_mu"]
    assert under["mu_error"] == pytest.approx(-0.72, abs=0.02)
    assert (
        under["outcome"] == "failed"
        and under["failure"] == "pivot_not_happened"
        and under["as_thesis"]
    )
    assert under["pivots"][0]["observed"] < 0.5 * under["pivots"][0]["planned"]
    assert (
        correct["outcome"] == "success"
        and correct["pivots"][0]["observed"] > 0.5 * correct["pivots"][0]["planned"]
    )


@pytest.mark.slow
def test_the_estimated_mu_carries_the_cracker_box_through_its_gripper_pivot(tmp_path) -> None:
    m = sensitivity_experiment.main(tmp_path, ["cracker_correct_mu"])["cracker_correct_mu"]
    assert m["outcome"] == "success" and m["requests"]["R4"] == [1, 0]


@pytest.mark.slow
@pytest.mark.xfail(
    strict=True,
    reason="not reproduced with our 1 s gripper pivot: with μ 20 % too high the pads hold "
    "1.66 N (median) through the 0.4 rad, 0.98 s pivot, 14 % under the 1.93 N that "
    "carries the box; it slides, but viscous friction (2 β_A π ρ² ≈ 64 N s/m) keeps "
    "it to 6.7 mm/s: 6.5 mm, and leaving the pads takes 50 mm (the front grasp is "
    "5 cm under the top edge); slipping avoidance then catches it. The thesis "
    "(4.1.1) states neither object D's size, mass and grasp nor its pivot's speed "
    "or length; with an 8 s pivot it drops (next test)",
)
def test_mu_over_estimated_by_18_percent_drops_the_object(tmp_path) -> None:
    m = sensitivity_experiment.main(tmp_path, ["cracker_mu_over_18"])["cracker_mu_over_18"]
    assert m["mu_error"] > 0.15 and m["requests"]["R4"] == [1, 0]
    pivot = m["plant_during_pivots"][0]
    assert (
        pivot["f_n_median"] < pivot["slip_threshold_f_n"]
    )  # the force is too low, as in the thesis
    assert m["failure"] == "object_dropped"


@pytest.mark.slow
@pytest.mark.xfail(
    strict=True,
    reason="issue 13, open: not reproduced on the honest plant (fails at 0851196 too; when it "
    "began is not bisected): with mu 0.85 for a true 0.71 the pads hold 1.61 N (median) of the "
    "1.93 N that carries the box through the 8.3 s pivot; it slides 38 mm at 4.6 mm/s, short of "
    "the ~45-50 mm that takes it out of the pads, and slipping avoidance catches it",
)
def test_through_an_8_s_gripper_pivot_mu_over_estimated_by_18_percent_lets_the_box_slide_out(
    tmp_path,
) -> None:
    """Pivot at 0.05 rad/s (planner.pivot_speed): the estimated μ carries the box, 0.85 lets it slide 50 mm out."""
    m = sensitivity_experiment.main(
        tmp_path, ["cracker_correct_mu_slow_pivot", "cracker_mu_over_18_slow_pivot"]
    )
    correct, over = m["cracker_correct_mu_slow_pivot"], m["cracker_mu_over_18_slow_pivot"]
    assert correct["outcome"] == "success" and correct["requests"]["R4"] == [1, 0]
    assert correct["plant_during_pivots"][0]["duration"] > 7.5
    assert correct["plant_while_held"]["max_slide"] < 0.02
    assert over["mu_error"] > 0.15 and over["requests"]["R4"] == [1, 0]
    assert over["failure"] == "object_dropped" and over["details"]["cause"] == "grasp_force_too_low"
    assert over["plant_while_held"]["max_slide"] > 0.045  # slid out of the pads, not let go
    assert over["as_thesis"]
