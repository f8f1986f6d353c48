"""Section 4.4 on the simulator: each experiment plans the thesis' modality sequence and the physics places
the product upright in its facing."""

from __future__ import annotations

import pytest

import pick_and_place

TILT_TOLERANCE = 0.15  # the scene's upright tolerance [rad]


def placed_upright_in_its_facing(m: dict) -> None:
    assert m["outcome"] == "success", m["message"]
    assert m["placed_in_facing"] and m["drops_before_release"] == []
    assert m["placed"]["facing"] == m["target"] and m["placed"]["tilt"] < TILT_TOLERANCE


@pytest.fixture(scope="module")
def experiments(tmp_path_factory) -> dict:
    return pick_and_place.main(tmp_path_factory.mktemp("pick_and_place"))


def test_p_a_into_the_narrow_shelf_needs_a_gripper_pivot_and_is_placed(tmp_path) -> None:
    """4.4.1, the only experiment in the fast suite: one gripper pivot (m = (1, 0)), the rest fixed grasp.

    The thesis pivots in R5; here the pivot is in R4, because a level front grasp of P_A cannot
    reach the pre-place of this cell (runner/planning/preplace.py).
    """
    m = pick_and_place.main(tmp_path, ["exp1"])["exp1"]
    assert m["matches_thesis"] and m["pivot_branch"] == m["thesis_branch"] == "gripper_pivot"
    assert m["pivot_request"] == "R4" and m["thesis_pivot_request"] == "R5"
    assert m["requests"]["R4"]["modalities"] == [1, 0]
    assert all(s["modalities"] == [0] for r, s in m["requests"].items() if r != "R4")
    placed_upright_in_its_facing(m)
    assert (tmp_path / "metrics.json").is_file()


@pytest.mark.slow
def test_p_b_standing_needs_no_pivoting(experiments) -> None:
    m = experiments["exp2"]
    assert m["matches_thesis"] and all(s["modalities"] == [0] for s in m["requests"].values())
    placed_upright_in_its_facing(m)


@pytest.mark.slow
def test_p_b_knocked_over_swings_upright_by_a_vertical_object_pivot(experiments) -> None:
    """4.4.3: lying label down, placed between two stocked facings with a tilt; the pivot happens with the arm still."""
    m = experiments["exp3"]
    assert m["matches_thesis"] and m["pivot_request"] == "R5"  # line 13 of Algorithm 1, at the pre-place
    assert m["pivot_branch"] == m["thesis_branch"] == "vertical_object_pivot"
    pivot = m["requests"]["R5"]
    assert pivot["modalities"] == [1, 0] and pivot["kinds"][0] == "vertical_object_pivot"
    assert m["requests"]["R4"]["modalities"] == [0]
    assert m["target_tilt"] > 0
    placed_upright_in_its_facing(m)


@pytest.mark.slow
def test_p_b_upside_down_is_grasped_from_above_and_never_pivots(experiments) -> None:
    """4.4.4 with the camera under the wrist at the place (as in every front grasp of this cell)."""
    m = experiments["exp4"]
    assert m["matches_thesis"] and m["grasped_from_above"] and m["camera_below_grasp_at_place"]
    assert not experiments["exp2"]["grasped_from_above"]
    assert all(s["modalities"] == [0] for s in m["requests"].values())
    placed_upright_in_its_facing(m)
