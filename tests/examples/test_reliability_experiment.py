"""Table 4.1 on the simulator by the thesis' protocol: the whole motion program per repetition, from
a random initial angle, with P_B held and the modality switch active."""

from __future__ import annotations

import numpy as np
import pytest
import reliability_experiment

ACCEPTABLE = (
    0.2  # 4.1.1: "deviations lower than 0.2 rad are acceptable for a large class of objects" [rad]
)
REPETITIONS = 2  # per speed: the shipped example makes the thesis' 6, a test keeps to two


@pytest.fixture(scope="module")
def metrics(tmp_path_factory) -> dict:
    out = tmp_path_factory.mktemp("reliability")
    return reliability_experiment.main(out, seed=3, repetitions=REPETITIONS)


def test_a_product_turned_in_its_grasps_sits_at_the_initial_angle_in_the_fingers() -> None:
    loaded = reliability_experiment.load(reliability_experiment.TASK)
    turned = reliability_experiment.with_initial_angle(loaded, 0.05)
    for grasp in loaded.products["P_B"].grasps:
        T_grasp_object = np.linalg.inv(grasp.pose.matrix())
        T_turned = np.linalg.inv(turned.products["P_B"].grasp(grasp.name).pose.matrix())
        R = T_turned[:3, :3] @ T_grasp_object[:3, :3].T
        assert np.arctan2(R[1, 0], R[0, 0]) == pytest.approx(0.05)  # about the grasp axis z
        assert np.allclose(T_turned[:3, 3], R @ T_grasp_object[:3, 3])  # about the grasp point


@pytest.mark.slow
def test_the_robot_never_dropped_the_item(metrics) -> None:
    runs = metrics["repetitions"]
    assert [r["outcome"] for r in runs] == ["success"] * 2 * REPETITIONS, [
        r["message"] for r in runs
    ]
    assert metrics["drops"] == 0
    assert {metrics[s]["n"] for s in ("slow", "fast")} == {REPETITIONS}


def completed(metrics) -> list[dict]:
    """The repetitions that ran their whole program (a drop ends one early)."""
    return [r for r in metrics["repetitions"] if r["deviation"] is not None]


@pytest.mark.slow
def test_a_dropped_repetition_is_counted_as_a_drop(metrics) -> None:
    dropped = [r for r in metrics["repetitions"] if r["failure"] == "object_dropped"]
    assert metrics["drops"] >= len(dropped)
    assert sum(metrics[s]["failed"] for s in ("slow", "fast")) == len(metrics["repetitions"]) - len(
        completed(metrics)
    )


@pytest.mark.slow
def test_each_repetition_starts_at_its_own_initial_angle_in_the_thesis_range(metrics) -> None:
    angles = [r["initial_angle"] for r in metrics["repetitions"]]
    assert len(set(angles)) == len(angles)
    assert all(-0.028 <= a <= 0.060 for a in angles)
    assert metrics["protocol"]["repetitions_per_speed"] == REPETITIONS


@pytest.mark.slow
def test_gripper_pivoting_is_switched_on_only_for_the_rotation_about_the_pivot_axis(
    metrics,
) -> None:
    assert completed(metrics)
    for run in completed(metrics):
        assert len(run["motions"]) == 6
        for name, motion in run["motions"].items():
            if name.startswith("rotation_z"):
                assert motion["pivoting_share"] > 0.5
            else:
                assert motion["pivoting_share"] == 0.0


@pytest.mark.slow
def test_the_whole_program_keeps_the_deviation_acceptable_at_both_speeds(metrics) -> None:
    for speed in ("slow", "fast"):
        assert metrics[speed]["max"] < ACCEPTABLE


@pytest.mark.slow
def test_during_a_gripper_pivot_the_object_stays_hanging_while_the_fingers_turn(metrics) -> None:
    """3.6.2: the in-hand angle follows the gripper's ±0.3 rad turn, the object's own stays vertical."""
    for run in completed(metrics):
        assert run["motions"][f"rotation_z_{run['speed']}"]["max_excursion"] > 0.8 * 0.3


@pytest.mark.slow
def test_the_controller_reads_torques_with_the_scale_the_torsional_rub_found(metrics) -> None:
    torque = metrics["controller"]["torque_scale"]
    assert 0.8 < torque["scale"] < 1.2 and "calibrated" in torque["source"]


@pytest.mark.slow
def test_the_plant_pad_is_as_soft_in_torsion_as_a_silicone_one(metrics) -> None:
    assert 0.2 <= metrics["plant"]["pad_torsional_stiffness"] <= 1.0  # Mindlin, G 0.1-0.5 MPa


@pytest.mark.slow
def test_the_last_gripper_pivot_leaves_the_object_near_its_true_hang(metrics) -> None:
    """3.6.2 at f_nP: the object ends where its CoM hangs below the grasp point, give or take the
    friction torque the pads still carry at k_s = 1.1 (~3 mN m over P_B's ~0.12 N m lever)."""
    for run in completed(metrics):
        assert abs(run["end_off_hang"]) < 0.04
        assert run["hang_floor"] == pytest.approx(abs(run["hang_angle"] - run["start_angle"]))
        assert run["deviation"] == pytest.approx(abs(run["end_angle"] - run["start_angle"]))


@pytest.mark.slow
def test_the_slow_gripper_pivot_ends_behind_its_plan_on_the_hang_side(metrics) -> None:
    """The last leg turns the fingers back about a still object (3.6.2); P_B starts it below its
    hang, so gravity and the pads' drag both turn it with the fingers, and a slow leg ends behind
    the planned in-hand angle: a grasp force, the only brake (3.61), can add lag, never undo it.
    (A fast leg swings the object and may end just ahead: +0.003 rad at seed 31, having crept
    past its hang in the earlier motions.)"""
    slow = [r for r in completed(metrics) if r["speed"] == "slow"]
    assert slow
    for run in slow:
        assert run["motions"]["rotation_z_slow"]["last_leg_lead_end"] < 0.0


def test_the_last_leg_of_a_planned_pivot_is_its_last_monotone_run() -> None:
    pivot = np.r_[np.linspace(0.0, -0.3, 10), np.linspace(-0.3, 0.3, 20)[1:], 0.3, 0.2, 0.1, 0.0]
    assert reliability_experiment.last_leg(pivot) == (29, -1.0)
    assert reliability_experiment.last_leg(np.linspace(0.0, 0.3, 5)) == (0, 1.0)
    assert reliability_experiment.last_leg(np.zeros(4)) == (0, 0.0)


def test_p_b_hangs_off_the_geometric_zero_by_its_com_offset() -> None:
    """P_B's true CoM sits 4 mm off the hanging line, 50.5 mm below the grasp: atan(4 / 50.5)."""
    import reliability_hang

    loaded = reliability_experiment.load(reliability_experiment.TASK)
    x, y, z = np.eye(3)
    R_world_grasp = np.column_stack([x, z, -y])  # grasp axis horizontal, grasp y up
    hang = [
        reliability_hang.true_hang_angle(
            reliability_experiment.with_initial_angle(loaded, theta0), "front", R_world_grasp
        )
        for theta0 in (0.0, 0.05)
    ]
    assert abs(hang[0]) == pytest.approx(np.arctan2(0.004, 0.0505), abs=1e-3)
    assert abs(hang[1] - hang[0]) == pytest.approx(0.05, abs=1e-6)  # turned with the grasp
