"""Failures that only planning can find name what is in the way, by the names a user wrote.

Each case is a committed task YAML against the shipped cell and products (tests/planning/tasks/),
planned through the real CLI; every failure line and the exit code 1 of a failed plan are exact.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from runner.cli import app

REPO = Path(__file__).resolve().parents[2]
TASKS = Path(__file__).parent / "tasks"

OUT_OF_REACH = [
    (
        "grasp 'top': R1 failed (unreachable_pose): the pre-grasp 'top' of the P_A at its "
        "pick pose: pose of 'grasp_frame' at [1.84, 0.08, 0.305] m is 1.84 m from the arm's "
        "shoulder (joint 'iiwa_joint_2'), beyond the arm's reach of 1.06 m"
    ),
    (
        "grasp 'front': R1 failed (unreachable_pose): the pre-grasp 'front' of the P_A at "
        "its pick pose: pose of 'grasp_frame' at [1.72, 0.08, 0.145] m is 1.73 m from the "
        "arm's shoulder (joint 'iiwa_joint_2'), beyond the arm's reach of 1.06 m"
    ),
]
HAND_IN_SHELF = [
    (
        "grasp 'top': R1 failed (unreachable_pose): the pre-grasp 'top' of the P_A at its "
        "pick pose: pose of 'grasp_frame' at [0.665, -0.52, 0.265] m is 0.85 m from the "
        "arm's shoulder (joint 'iiwa_joint_2'), within the arm's reach of 1.06 m, but no "
        "configuration within the joint limits reaches it in this orientation"
    ),
    (
        "grasp 'front': R1 failed (collision_at_goal): the pre-grasp 'front' of the P_A at "
        "its pick pose: every IK solution for 'grasp_frame' at [0.545, -0.52, 0.105] m "
        "collides: the robot's link 'iiwa_link_5' hits the board of layer 'bottom' of shelf "
        "'right_shelf' (in 36 of 36); the robot's link 'iiwa_link_6' hits the board of layer "
        "'bottom' of shelf 'right_shelf' (in 36 of 36); the robot's link 'iiwa_link_7' hits "
        "the board of layer 'bottom' of shelf 'right_shelf' (in 36 of 36)"
    ),
]
BETWEEN_NEIGHBOURS = [
    (
        "grasp 'top': R1 failed (unreachable_pose): the pre-grasp 'top' of the P_A at its "
        "pick pose: pose of 'grasp_frame' at [0.84, 0.08, 0.305] m is 0.84 m from the arm's "
        "shoulder (joint 'iiwa_joint_2'), within the arm's reach of 1.06 m, but no "
        "configuration within the joint limits reaches it in this orientation"
    ),
    (
        "grasp 'top': R1 failed (unreachable_pose): the pre-grasp 'top' of the P_A at its "
        "pick pose: pose of 'grasp_frame' at [0.84, 0.08, 0.305] m is 0.84 m from the arm's "
        "shoulder (joint 'iiwa_joint_2'), within the arm's reach of 1.06 m, but no "
        "configuration within the joint limits reaches it in this orientation"
    ),
    (
        "grasp 'front': R5 failed (collision_at_goal): the place of the P_A in facing 'f4' "
        "of layer 'bottom' of shelf 'right_shelf': every IK solution for 'pivot_frame' at "
        "[0.3, -0.53, 0.215] m collides: the robot's link 'wsg_finger_left' hits the stocked "
        "P_B (stock[0]) in facing 'f5' of layer 'bottom' of shelf 'right_shelf' (in 140 of "
        "140); the robot's link 'wsg_finger_right' hits the P_A placed by job 'first' in "
        "facing 'f3' of layer 'bottom' of shelf 'right_shelf' (in 140 of 140); the robot's "
        "link 'wsg_palm' hits the stocked P_B (stock[0]) in facing 'f5' of layer 'bottom' of "
        "shelf 'right_shelf' (in 59 of 140)"
    ),
]


def failure_lines(output: str) -> list[str]:
    """The per-grasp failure lines of a plan summary."""
    return [line.strip() for line in output.splitlines() if line.startswith("    grasp ")]


def test_a_pick_out_of_reach_gives_its_distance_from_the_shoulder_and_the_reach_in_a_real_process():
    proc = subprocess.run(
        [sys.executable, "-m", "runner", "plan", str(TASKS / "out_of_reach.yaml")],
        capture_output=True,
        text=True,
        timeout=300,
        cwd=REPO,
    )
    assert proc.returncode == 1, proc.stderr
    assert failure_lines(proc.stdout) == OUT_OF_REACH
    assert "Traceback" not in proc.stdout + proc.stderr


@pytest.mark.parametrize(
    "task, expected", [("hand_in_shelf", HAND_IN_SHELF), ("between_neighbours", BETWEEN_NEIGHBOURS)]
)
def test_a_blocked_goal_names_the_fixture_stock_or_placed_product_in_the_way(task, expected):
    result = CliRunner().invoke(app, ["run", "--dry-run", str(TASKS / f"{task}.yaml")])
    assert result.exit_code == 1, result.output
    assert failure_lines(result.output) == expected


def test_the_earlier_job_that_blocks_the_later_one_was_itself_planned():
    result = CliRunner().invoke(app, ["plan", str(TASKS / "between_neighbours.yaml")])
    assert "first (P_A): grasp 'front', planned in" in result.output
    assert "between (P_A): NO PLAN after" in result.output


def test_plan_refuses_a_statically_blocked_facing_with_the_located_error_and_exit_2():
    bad = REPO / "tests" / "config" / "project" / "bad" / "facing_stocked.yaml"
    result = CliRunner().invoke(app, ["plan", str(bad)])
    assert result.exit_code == 2
    assert (
        "facing_stocked.yaml:15:12: jobs[0].place: facing 'b' of layer 'low' of shelf 'shelf' is already "
        "stocked with box (stock[0])" in result.output
    )
