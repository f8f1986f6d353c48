"""R4 keeps the grasp of the lift (4.4: m_41 = 0 in every experiment); R5 must be left by the retreat."""

from __future__ import annotations

import numpy as np
import pytest

from runner.planning.exceptions import GoalRejectedError, PlanningError
from runner.planning.manipulator_planner import ManipulatorPlanner, Model, Target
from runner.planning.preplace import fixed_grasp_preplace, preplace_pose
from runner.planning.retreat import RetreatCheck, retreat_direction
from runner.planning.segment import SLIPPING_AVOIDANCE
from runner.robot import PIVOT_FRAME, Robot
from runner.world import World
from tests.planning import scenes
from tests.shipped import shipped_robot


@pytest.fixture(scope="module")
def robot() -> Robot:
    return shipped_robot()


def planner(robot: Robot, world: World, **kwargs) -> ManipulatorPlanner:
    return ManipulatorPlanner(robot, world, rng=np.random.default_rng(0), **kwargs)


def holding(robot: Robot, scene: scenes.Scene) -> np.ndarray:
    """The scene's start as an augmented configuration, pivot at 0."""
    return robot.full_q(scene.q0, 0.0, scene.world.held.opening)


def test_preplace_is_backed_out_of_the_facing_and_raised():
    T = preplace_pose(scenes.pose(0.6, 0.0, 0.3, yaw=np.pi / 2), 0.08, 0.02)
    assert np.allclose(T[:3, 3], [0.6, 0.08, 0.32]) and np.allclose(
        T[:3, :3], scenes.pose(0, 0, 0, yaw=np.pi / 2)[:3, :3]
    )


def test_reachable_preplace_is_a_standard_object_goal(robot):
    scene = scenes.easy_place(robot)
    segment = fixed_grasp_preplace(planner(robot, scene.world), holding(robot, scene), scene.T_goal)
    q = robot.full_q(segment.q_end, segment.pivot_end, scene.world.held.opening)
    assert np.allclose(scene.world.object_pose(q), scene.T_goal, atol=1e-3)


def test_preplace_out_of_reach_of_the_fixed_grasp_keeps_the_grasp_and_leaves_the_turn_to_r5(robot):
    """The lying box cannot stand at the goal without turning in the fingers: R4 brings its grasp point there."""
    scene = scenes.lying_to_standing(robot)
    p = planner(robot, scene.world)
    with pytest.raises(PlanningError):
        p.plan(holding(robot, scene), scene.T_goal, Target.OBJECT, Model.STANDARD)
    segment = fixed_grasp_preplace(p, holding(robot, scene), scene.T_goal)
    assert segment.modality == SLIPPING_AVOIDANCE and np.all(segment.pivot == 0.0)
    q = robot.full_q(segment.q_end, segment.pivot_end, scene.world.held.opening)
    T_goal_pivot = scene.T_goal @ np.linalg.inv(scene.world.held.T_grasp_object0)
    assert np.allclose(robot.frame_pose(q, PIVOT_FRAME)[:3, 3], T_goal_pivot[:3, 3], atol=2e-3)
    assert not np.allclose(
        scene.world.object_pose(q)[:3, :3], scene.T_goal[:3, :3], atol=0.05
    )  # still lying


def test_retreat_check_rejects_a_configuration_with_a_wall_behind_the_hand(robot):
    q = robot.full_q(scenes.HOME)
    T = robot.frame_pose(q, robot.grasp_frame)
    behind = T[:3, 3] + 0.06 * retreat_direction(T)
    open_space = RetreatCheck(robot, World(robot, [scenes.floor()]), 0.08)
    walled = RetreatCheck(
        robot,
        World(robot, [scenes.floor(), scenes.box("wall", tuple(behind), (0.02, 0.4, 0.4))]),
        0.08,
    )
    assert open_space(q) and not walled(q)


def test_goal_failing_the_goal_check_is_rejected_not_reported_in_collision(robot):
    scene = scenes.easy_place(robot)
    never = planner(robot, scene.world, goal_check=lambda q: False)
    with pytest.raises(GoalRejectedError, match="goal check"):
        never.plan(holding(robot, scene), scene.T_goal, Target.OBJECT, Model.STANDARD)
