"""Section 4.1: the object hangs vertical all along; the modality switch follows the virtual joint speed."""

from __future__ import annotations

import numpy as np
import pytest

from runner.config.fixture import Box
from runner.planning.manipulator_planner import ManipulatorPlanner
from runner.planning.vertical_object_planner import (
    MAX_AXIS_TILT,
    SWITCH_THRESHOLD,
    VerticalObjectPlanner,
    modality_switches,
)
from runner.robot import Robot
from runner.world import World
from tests.planning import scenes
from tests.shipped import shipped_robot


@pytest.fixture(scope="module")
def robot() -> Robot:
    return shipped_robot()


def test_switch_marks_pivoting_only_where_the_virtual_joint_moves_faster_than_the_threshold():
    t = np.linspace(0.0, 3.0, 301)
    pivot = np.where(
        t < 1.0, 0.0, np.where(t < 2.0, 0.5 * (t - 1.0), 0.5)
    )  # 0.5 rad/s between 1 s and 2 s
    modes, switches = modality_switches(t, pivot)
    assert (
        modes[t < 0.98].max() == 0
        and modes[(t > 1.02) & (t < 1.98)].min() == 1
        and modes[t > 2.02].max() == 0
    )
    assert [s.modality for s in switches] == [0, 1, 0]
    assert switches[1].t == pytest.approx(1.0, abs=0.02) and switches[2].t == pytest.approx(
        2.0, abs=0.02
    )
    slow = (
        0.5 * SWITCH_THRESHOLD * t
    )  # creeping below the threshold is numerical noise, not pivoting
    assert modality_switches(t, slow)[0].max() == 0


def floor_to_desk(robot: Robot) -> tuple[World, np.ndarray, np.ndarray]:
    desk = Box("desk", scenes.pose(0.0, 0.75, 0.1), np.array([0.6, 0.4, 0.2]))
    world = World(robot, [scenes.floor(), desk], scenes.held(scenes.pose(*scenes.TOP_GRASP)))
    return world, scenes.pose(0.6, 0.0, 0.0), scenes.pose(0.0, 0.62, 0.21, yaw=np.pi / 2)


def test_object_hangs_vertical_through_the_motion_and_reaches_the_goal_angle(robot):
    world, start, goal = floor_to_desk(robot)
    planner = ManipulatorPlanner(robot, world, rng=np.random.default_rng(0))
    plan = VerticalObjectPlanner(planner).plan(
        start, goal, 0.0, np.pi / 4, robot.full_q(scenes.HOME, 0.0, 0.035)
    )
    assert plan.alpha_start == pytest.approx(0.0, abs=0.05) and plan.alpha_goal == pytest.approx(
        np.pi / 4, abs=0.05
    )
    held = world.held
    for q, theta in zip(plan.segment.q[::5], plan.segment.pivot[::5]):
        full = robot.full_q(q, theta, held.opening)
        com = world.object_pose(full) @ np.r_[held.com, 1.0]
        down = com[:3] - robot.frame_pose(full, robot.grasp_frame)[:3, 3]
        angle = np.arccos(np.clip(-down[2] / np.linalg.norm(down), -1, 1))  # (4.1)
        assert angle <= MAX_AXIS_TILT + 0.02
    assert plan.segment.modality_samples.max() == 1  # alpha changed, so it pivoted somewhere
    assert not world.in_collision(
        robot.full_q(plan.segment.q_end, plan.segment.pivot_end, held.opening)
    )


def test_free_goal_angle_is_chosen_by_the_planner(robot):
    world, start, goal = floor_to_desk(robot)
    planner = ManipulatorPlanner(robot, world, rng=np.random.default_rng(1))
    plan = VerticalObjectPlanner(planner).plan(
        start, goal, 0.0, None, robot.full_q(scenes.HOME, 0.0, 0.035)
    )
    final = robot.full_q(plan.segment.q_end, plan.segment.pivot_end, world.held.opening)
    assert np.allclose(world.object_pose(final)[:3, 3], goal[:3, 3], atol=2e-3)


@pytest.mark.parametrize("alpha", [0.0, np.pi / 4])
def test_equal_start_and_goal_angles_are_planned_without_any_pivot(robot, alpha):
    """Fig. 4.6's grey cells: the gripper only turns about the vertical, the object never pivots."""
    world, start, goal = floor_to_desk(robot)
    planner = ManipulatorPlanner(robot, world, rng=np.random.default_rng(0))
    plan = VerticalObjectPlanner(planner).plan(
        start, goal, alpha, alpha, robot.full_q(scenes.HOME, 0.0, 0.035)
    )
    assert plan.segment.modality_samples.max() == 0
    assert np.ptp(plan.segment.pivot) < 1e-3 and plan.alpha_goal == pytest.approx(alpha, abs=1e-3)
    final = robot.full_q(plan.segment.q_end, plan.segment.pivot_end, world.held.opening)
    assert np.allclose(world.object_pose(final)[:3, 3], goal[:3, 3], atol=2e-3)
    assert not world.in_collision(final)
