"""Joint margin of a grasp's approach and lift over the spread of the product's true pose (issue 12)."""

from __future__ import annotations

import numpy as np
import pytest

from runner.config import ConfigLoader
from runner.execution.timed_cartesian_move import InterpolationError, interpolated_move
from runner.planning.cell_scene import T_base_world, fixture_boxes
from runner.planning.ik import MARGIN_IK, joint_margin, solve_ik
from runner.planning.pose_spread import UNREACHED, SpreadCheck, spread_corners
from runner.planning.task_planner import plan_job
from runner.registry import SkillRegistry
from runner.robot import Robot
from tests.shipped import ROOT

# R1's pre-grasp configuration plain DLS chose for P_B's front grasp on the left of the tray
# (pb_left_top): joint 5 near its limit, which a few degrees of yaw push the lift over.
PLAIN_PREGRASP = np.array([-0.35, 1.01, 0.22, -1.81, 2.89, 1.21, -0.1])
# R1's nearest pre-grasp configuration for P_A's front grasp on the right of the tray
# (pa_right_bottom), which a check following the moves with the IK's limit task passed (0.057 rad).
PA_NEAREST = np.array([0.8255, 1.3536, -0.8097, -1.7721, -2.6643, 1.0613, 0.6346])


@pytest.fixture(scope="module")
def loaded():
    return ConfigLoader(SkillRegistry.default()).load_task(ROOT / "tasks" / "refill.yaml")


def check(loaded, job_name: str, xy: float, yaw: float, **ik) -> tuple[Robot, SpreadCheck]:
    robot = Robot.from_cell(loaded.cell)
    job = next(j for j in loaded.task.jobs if j.name == job_name)
    grasp = loaded.products[job.product].grasp("front")
    T_base_object = T_base_world(loaded.cell) @ job.pick.matrix()
    return robot, SpreadCheck(
        robot,
        T_base_object,
        grasp.pregrasp.pose.matrix(),
        grasp.pose.matrix(),
        loaded.task.planner.lift_height,
        tuple(spread_corners(xy, yaw)),
        0.02,
        **ik,
    )


def executed_margin(spread: SpreadCheck, q: np.ndarray, corner: np.ndarray) -> float:
    """The smallest joint margin [rad] of the stages' interpolated approach and lift with the
    product at `corner`, from the pre-grasp the servo's plain DLS reaches; UNREACHED when lost."""
    robot, arm = spread.robot, spread.robot.index.arm
    T_object = spread.T_base_object @ corner
    T = T_object @ spread.T_object_pregrasp
    q_pregrasp = solve_ik(robot, robot.grasp_frame, T, robot.full_q(q), arm)
    if q_pregrasp is None:
        return UNREACHED
    try:
        approach = interpolated_move(
            robot, q_pregrasp[arm], T_object @ spread.T_object_grasp, 0.05, 0.5
        )
        T_lift = robot.T_world_grasp(approach.q[-1])
        T_lift[2, 3] += spread.lift
        lift = interpolated_move(robot, approach.q[-1], T_lift, 0.05, 0.5)
    except InterpolationError:
        return UNREACHED
    path = np.vstack([approach.q, lift.q])
    return min(joint_margin(x, robot.lower, robot.upper).margin for x in path)


def test_the_spread_has_eight_corners_at_plus_minus_xy_and_yaw() -> None:
    corners = spread_corners(0.01, 0.05)
    assert len(corners) == 8
    assert {tuple(np.round(c[:2, 3], 3)) for c in corners} == {
        (-0.01, -0.01),
        (-0.01, 0.01),
        (0.01, -0.01),
        (0.01, 0.01),
    }
    yaws = {round(float(np.arctan2(c[1, 0], c[0, 0])), 3) for c in corners}
    assert yaws == {-0.05, 0.05}
    assert len(spread_corners(0.0, 0.0)) == 1 and np.allclose(
        spread_corners(0.0, 0.0)[0], np.eye(4)
    )


def test_the_near_limit_configuration_fails_the_spread_of_a_few_degrees(loaded) -> None:
    robot, spread = check(loaded, "pb_left_top", 0.01, 0.087)
    at_rough = check(loaded, "pb_left_top", 0.0, 0.0)[1]
    q = robot.full_q(PLAIN_PREGRASP)
    assert at_rough.margin(q).margin > UNREACHED  # at the rough pose it still works ...
    worst = spread.margin(q)
    assert worst.margin < 0.02 and not spread(q)  # ... but not over the spread
    assert worst.joint in ("iiwa_joint_5", "pre-grasp", "path")


def test_the_planner_chooses_a_pregrasp_configuration_that_holds_over_the_spread(loaded) -> None:
    job = next(j for j in loaded.task.jobs if j.name == "pb_left_top")
    plan = plan_job(
        loaded.task, job, loaded.products[job.product], loaded.cell, fixture_boxes(loaded.cell)
    )
    assert plan.feasible
    spread = plan.chosen.spread
    assert spread.margin >= loaded.task.planner.pose_uncertainty.joint_margin
    assert spread.joint in loaded.cell.robot.arm_joints


def test_a_configuration_is_measured_once_whatever_its_pivot_opening_and_rounding(
    loaded, monkeypatch
) -> None:
    robot, spread = check(loaded, "pa_right_bottom", 0.01, 0.087)
    fresh = check(loaded, "pa_right_bottom", 0.01, 0.087)[1]
    measured = []
    corner_margin = SpreadCheck.corner_margin

    def counted(self, q, corner):
        measured.append((id(self), corner.tobytes()))
        return corner_margin(self, q, corner)

    monkeypatch.setattr(SpreadCheck, "corner_margin", counted)
    q = robot.full_q(PA_NEAREST)
    assert not spread(q)
    # a timed request ends a rounding error off the goal the check measured
    q_end = np.nextafter(PA_NEAREST, np.inf)
    worst = spread.margin(robot.full_q(q_end, 0.3, 0.02))
    spread.margin(q)
    again = fresh.margin(q)
    ours = [m for m in measured if m[0] == id(spread)]
    assert len(ours) == len(set(ours)) == 8  # each corner measured once
    assert (worst.margin, worst.joint) == (again.margin, again.joint)
    assert np.array_equal(worst.corner, again.corner)


def test_the_check_finds_short_the_corners_where_the_stage_moves_come_short(loaded) -> None:
    robot, spread = check(loaded, "pa_right_bottom", 0.01, 0.087)
    with_limit_task = check(loaded, "pa_right_bottom", 0.01, 0.087, ik=MARGIN_IK)[1]
    q = robot.full_q(PA_NEAREST)
    short = [spread.corner_margin(q, c).margin < 0.02 for c in spread.corners]
    executed = [executed_margin(spread, PA_NEAREST, c) < 0.02 for c in spread.corners]
    assert short == executed and 0 < sum(short) < 8
    assert with_limit_task(q)  # the limit task follows moves the stages do not make
