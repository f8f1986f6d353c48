"""Table 4.1 on the simulator: tool motions with P_B held and the modality switch active."""

from __future__ import annotations

import pytest
import reliability_experiment

ACCEPTABLE = (
    0.2  # 4.1.1: "deviations lower than 0.2 rad are acceptable for a large class of objects" [rad]
)


@pytest.fixture(scope="module")
def metrics(tmp_path_factory) -> dict:
    return reliability_experiment.main(tmp_path_factory.mktemp("reliability"))


@pytest.mark.slow
def test_the_robot_never_dropped_the_item(metrics) -> None:
    assert metrics["outcome"] == "success", metrics["message"]
    assert metrics["drops_while_held"] == []
    assert len(metrics["motions"]) == 12 and {r["n"] for r in metrics["table_4_1"].values()} == {6}


@pytest.mark.slow
def test_gripper_pivoting_is_switched_on_only_for_the_rotation_about_the_pivot_axis(
    metrics,
) -> None:
    for name, motion in metrics["motions"].items():
        if name.startswith("rotation_z"):
            assert motion["pivoting_share"] > 0.5
        else:
            assert motion["pivoting_share"] == 0.0


@pytest.mark.slow
def test_motions_in_slipping_avoidance_keep_the_deviation_acceptable(metrics) -> None:
    fixed = [m["deviation"] for m in metrics["motions"].values() if m["pivoting_share"] == 0.0]
    assert len(fixed) == 10 and max(fixed) < ACCEPTABLE


@pytest.mark.slow
def test_slow_motions_deviate_no_more_than_table_4_1_allows(metrics) -> None:
    slow = metrics["table_4_1"]["slow"]
    assert slow["mean"] < ACCEPTABLE and slow["max"] < ACCEPTABLE


@pytest.mark.slow
def test_fast_motions_deviate_no_more_than_table_4_1_allows(metrics) -> None:
    assert metrics["table_4_1"]["fast"]["max"] < ACCEPTABLE


@pytest.mark.slow
def test_during_a_gripper_pivot_the_object_stays_hanging_while_the_fingers_turn(metrics) -> None:
    """3.6.2: the in-hand angle follows the gripper's ±0.3 rad turn, the object's own stays vertical."""
    for speed in ("slow", "fast"):
        assert metrics["motions"][f"rotation_z_{speed}"]["max_excursion"] > 0.8 * 0.3
