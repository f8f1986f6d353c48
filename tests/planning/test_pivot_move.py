"""Algorithm 1 (PivotingPlan) on the scenes of figure 4.11, with real models and collision checks."""

from __future__ import annotations

import numpy as np
import pytest

from runner.planning.exceptions import PivotNotOfferedError
from runner.planning.manipulator_planner import ManipulatorPlanner
from runner.planning.motion_planner import PlannerSettings
from runner.planning.segment import PIVOTING, SLIPPING_AVOIDANCE
from runner.robot import PIVOT_SPEED, Robot
from skills.pivot_move import PivotingPlan
from tests.planning import scenes
from tests.planning.checks import segment_problems
from tests.shipped import shipped_robot


@pytest.fixture(scope="module")
def robot() -> Robot:
    return shipped_robot()


def run(
    robot: Robot, scene: scenes.Scene, seed: int = 0, settings: PlannerSettings = PlannerSettings()
):
    planner = ManipulatorPlanner(robot, scene.world, settings, rng=np.random.default_rng(seed))
    return PivotingPlan(planner)(scene.q0, scene.T_goal, 0.0)


def reaches_goal(robot: Robot, scene: scenes.Scene, result) -> bool:
    last = result.segments[-1]
    q = robot.full_q(last.q_end, last.pivot_end, scene.world.held.opening)
    return np.allclose(scene.world.object_pose(q), scene.T_goal, atol=1e-3)


def test_easy_place_needs_no_pivot(robot):
    scene = scenes.easy_place(robot)
    result = run(robot, scene)
    assert result.branch == "standard"
    assert result.modalities == (SLIPPING_AVOIDANCE,)
    assert reaches_goal(robot, scene, result)


def test_lying_product_to_standing_place_takes_vertical_object_pivot(robot):
    scene = scenes.lying_to_standing(robot)
    result = run(robot, scene)
    assert result.branch == "vertical_object_pivot"
    assert result.modalities == (PIVOTING, SLIPPING_AVOIDANCE)
    hold = result.segments[0]
    assert np.allclose(hold.q, scene.q0)  # q_r1(t) = q0 (Algorithm 1, line 13)
    assert abs(abs(hold.pivot_end) - np.pi / 2) < 0.05  # lying -> hanging is a quarter turn
    assert reaches_goal(robot, scene, result)


def test_narrow_shelf_takes_gripper_pivot_about_fixed_grasp_point(robot):
    scene = scenes.narrow_shelf(robot)
    result = run(robot, scene)
    assert result.branch == "gripper_pivot"
    assert result.modalities == (PIVOTING, SLIPPING_AVOIDANCE)
    pivot = result.segments[0]
    opening = scene.world.held.opening
    points = [
        robot.frame_pose(robot.full_q(q, p, opening), robot.grasp_frame)[:3, 3]
        for q, p in zip(pivot.q, pivot.pivot)
    ]
    assert np.max(np.linalg.norm(np.array(points) - points[0], axis=1)) < 0.006
    assert abs(pivot.pivot_end - pivot.pivot[0]) > 0.2
    assert reaches_goal(robot, scene, result)


def test_the_gripper_pivot_turns_no_faster_than_the_task_allows(robot):
    """planner.pivot_speed [rad/s] times the virtual joint of the gripper pivot."""
    pivot = run(
        robot, scenes.narrow_shelf(robot), settings=PlannerSettings(pivot_speed=0.1)
    ).segments[0]
    speed = np.abs(np.gradient(pivot.pivot, pivot.t))
    assert 0.08 < speed.max() <= 0.1 * 1.02
    assert pivot.duration >= abs(pivot.pivot_end - pivot.pivot[0]) / 0.1


def test_a_pivot_speed_above_the_robots_is_capped_at_the_robots(robot):
    scene = scenes.narrow_shelf(robot)
    fast = run(robot, scene, settings=PlannerSettings(pivot_speed=5.0)).segments[0]
    assert np.abs(np.gradient(fast.pivot, fast.t)).max() <= PIVOT_SPEED * 1.02
    assert fast.duration == pytest.approx(run(robot, scene).segments[0].duration)


def test_after_the_gripper_pivot_the_product_goes_straight_into_the_layer(robot):
    """Lines 23-24 as a straight Cartesian move: the product keeps its orientation on the line to the place."""
    scene = scenes.narrow_shelf(robot)
    fixed = run(robot, scene).segments[1]
    opening = scene.world.held.opening
    poses = [
        scene.world.object_pose(robot.full_q(q, p, opening)) for q, p in zip(fixed.q, fixed.pivot)
    ]
    start, goal = poses[0][:3, 3], scene.T_goal[:3, 3]
    line = (goal - start) / np.linalg.norm(goal - start)
    off_line = [
        np.linalg.norm((T[:3, 3] - start) - np.dot(T[:3, 3] - start, line) * line) for T in poses
    ]
    assert max(off_line) < 0.001  # a straight joint-space move bows 2.7 mm off it here
    assert all(np.allclose(T[:3, :3], scene.T_goal[:3, :3], atol=0.01) for T in poses)
    assert reaches_goal(robot, scene, run(robot, scene))


@pytest.mark.parametrize("make", [scenes.easy_place, scenes.lying_to_standing, scenes.narrow_shelf])
def test_every_segment_is_collision_free_and_within_limits_when_rechecked_densely(robot, make):
    scene = make(robot)
    for seed in (1, 2):
        for segment in run(robot, scene, seed).segments:
            assert segment_problems(robot, scene.world, segment) == []


def test_pivoting_is_not_offered_when_grasped_at_the_centre_of_mass(robot):
    scene = scenes.narrow_shelf(robot)
    T_object_grasp = scenes.pose(
        0.0, 0.0, 0.07, np.pi / 2, 0.0, np.pi
    )  # front grasp through the CoM
    world = scene.world.with_held(scenes.held(T_object_grasp))
    planner = ManipulatorPlanner(robot, world)
    q0 = scenes.start_holding(robot, world, scenes.pose(0.7, 0.0, 0.3, yaw=np.pi))
    with pytest.raises(PivotNotOfferedError):  # the goal faces the product's front into the shelf,
        PivotingPlan(planner)(q0, scene.T_goal, 0.0)  # so a fixed grasp needs the gripper behind it
