"""IK, OMPL planning and TOPPRA timing on a real scene."""

from __future__ import annotations

import time

import numpy as np
import pytest

from runner.config.task import PLANNERS, PlannerConfig
from runner.planning.exceptions import (
    GoalInCollisionError,
    NoPathError,
    UnknownPlannerError,
    UnreachablePoseError,
)
from runner.planning.ik import ik_solutions
from runner.planning.manipulator_planner import ManipulatorPlanner, Model, Target
from runner.planning.motion_planner import PlannerSettings, plan_joint_path
from runner.planning.path_constraint import GraspPointBox
from runner.planning.timing import time_path
from runner.robot import Robot
from runner.world import Clearance, World
from tests.planning import scenes
from tests.planning.checks import segment_problems
from tests.shipped import shipped_robot


@pytest.fixture(scope="module")
def robot() -> Robot:
    return shipped_robot()


def test_ik_finds_several_distinct_solutions_within_limits(robot):
    rng = np.random.default_rng(0)
    arm = np.array([0.4, 0.7, -0.3, -1.3, 0.5, 0.8, -0.2])
    T = robot.T_world_grasp(arm)
    found = ik_solutions(
        robot, robot.grasp_frame, T, robot.full_q(np.zeros(7)), robot.index.arm, rng
    )
    assert len(found) >= 3
    for q in found:
        assert np.allclose(robot.frame_pose(q, robot.grasp_frame), T, atol=1e-3)
        assert np.all(q[robot.index.arm] >= robot.lower) and np.all(
            q[robot.index.arm] <= robot.upper
        )
    gaps = [np.linalg.norm(a - b) for i, a in enumerate(found) for b in found[i + 1 :]]
    assert min(gaps) > 0.4


def test_out_of_reach_pose_is_reported_as_unreachable(robot):
    planner = ManipulatorPlanner(robot, World(robot, [scenes.floor()]))
    with pytest.raises(UnreachablePoseError):
        planner.plan(
            robot.full_q(scenes.HOME), scenes.pose(2.0, 0.0, 0.5), Target.GRIPPER, Model.STANDARD
        )


def test_goal_inside_an_obstacle_is_reported_as_collision_at_goal(robot):
    T = robot.T_world_grasp(np.array([0.8, 0.6, 0.0, -1.2, 0.0, 1.0, 0.0]))
    world = World(robot, [scenes.floor(), scenes.box("block", tuple(T[:3, 3]), (0.2, 0.2, 0.2))])
    with pytest.raises(GoalInCollisionError):
        ManipulatorPlanner(robot, world).plan(
            robot.full_q(scenes.HOME), T, Target.GRIPPER, Model.STANDARD
        )


def test_planner_gives_up_when_the_goal_is_walled_in():
    lower, upper = -np.ones(2), np.ones(2)
    walled = lambda x: not (0.2 < np.max(np.abs(x - 0.6)) < 0.3)  # noqa: E731  a square wall around the goal
    with pytest.raises(NoPathError):
        plan_joint_path(
            walled,
            lower,
            upper,
            np.array([-0.9, -0.9]),
            [np.array([0.6, 0.6])],
            PlannerSettings(iterations=500),
        )


def test_a_first_goal_that_cannot_grow_a_tree_does_not_keep_the_other_goal_out():
    """OMPL draws goal states lazily (a new one as the goal tree grows): a first goal in a closed
    cell 0.02 wide kept the second, free goal out of a goal tree for good (the crackers' R4).
    The search from all goals alone: the nearest goal's own first search left out."""
    cell = lambda x: not (0.01 < np.max(np.abs(x - 0.6)) < 0.05)  # noqa: E731
    goals = [np.array([0.6, 0.6]), np.array([0.9, -0.9])]
    for seed in range(3):
        path = plan_joint_path(
            cell,
            -np.ones(2),
            np.ones(2),
            np.array([-0.9, -0.9]),
            goals,
            PlannerSettings(seed=seed, iterations=500, nearest=0.0),
        )
        assert np.array_equal(path[-1], goals[1])


def _free_end(goals: list[np.ndarray], seed: int, **settings: float) -> np.ndarray:
    """Where the path from the origin ends in the free square [-1, 1]^2, the nearest goal's own
    first search left out (it would find the near goal by itself)."""
    s = PlannerSettings(seed=seed, iterations=500, nearest=0.0, **settings)
    return plan_joint_path(lambda x: True, -np.ones(2), np.ones(2), np.zeros(2), goals, s)[-1]


def test_the_path_ends_at_the_nearer_goal_though_the_farther_one_connects_first():
    """In free space the search from both goals connects the first one listed (the far one) at
    once; the shortening share then searches from the nearer goal and keeps its shorter path
    (the nearest goal's own first search left out: it would find the near goal by itself)."""
    far, near = np.array([0.95, -0.95]), np.array([-0.15, 0.0])
    assert all(
        np.array_equal(_free_end([far, near], seed, shortening=0.0), far) for seed in range(4)
    )
    assert all(
        np.array_equal(_free_end([far, near], seed, shortening=0.5), near) for seed in range(4)
    )


def test_a_path_within_twice_the_nearest_goals_distance_is_not_shortened():
    """The far goal (0.3 rad) connects first; the near one (0.2 rad) is searched only when the
    path counts as a detour: not at the default 2 times its distance, at 1 time it is."""
    far, near = np.array([0.3, 0.0]), np.array([-0.2, 0.0])
    assert all(np.array_equal(_free_end([far, near], seed, detour=2.0), far) for seed in range(4))
    assert all(np.array_equal(_free_end([far, near], seed, detour=1.0), near) for seed in range(4))


def test_the_nearest_goal_searched_alone_first_gives_the_short_path_at_once():
    """From all goals at once the far one connects first; the nearest goal's own search (a tenth
    of the budget) finds its path before any other goal is searched: nothing left to shorten."""
    start, far, near = np.zeros(2), np.array([0.95, -0.95]), np.array([-0.15, 0.0])
    free = lambda x: True  # noqa: E731
    for seed in range(4):
        settings = PlannerSettings(seed=seed, iterations=500, shortening=0.0)
        path = plan_joint_path(free, -np.ones(2), np.ones(2), start, [far, near], settings)
        assert np.array_equal(path[-1], near)


def _slit(x: np.ndarray) -> bool:
    """A wall at x0 = 0 with a narrow slit near x1 = 0.7: the search needs many iterations."""
    return abs(x[0]) > 0.05 or abs(x[1] - 0.7) < 0.04


def _slowed(valid, delay: float):
    """The same checker on a loaded machine: every check takes `delay` [s] longer."""

    def slow(x: np.ndarray) -> bool:
        time.sleep(delay)
        return valid(x)

    return slow


def test_same_seed_gives_the_same_path_however_loaded_the_machine_is():
    lower, upper, start, goal = (
        -np.ones(3),
        np.ones(3),
        np.array([-0.8, -0.8, 0.0]),
        np.array([0.8, -0.8, 0.3]),
    )

    def plan(valid, seed):
        return plan_joint_path(
            valid, lower, upper, start, [goal], PlannerSettings(seed=seed, check_step=0.05)
        )

    idle = plan(_slit, 4)
    assert len(idle) > 2  # the straight line is blocked: the slit had to be found
    assert np.array_equal(idle, plan(_slit, 4))
    assert np.array_equal(idle, plan(_slowed(_slit, 2e-5), 4))
    assert not np.array_equal(idle, plan(_slit, 5))


def test_planned_request_goes_around_an_obstacle_and_respects_limits(robot):
    world = World(robot, [scenes.floor(), scenes.box("wall", (0.55, 0.0, 0.45), (0.3, 0.02, 0.7))])
    planner = ManipulatorPlanner(
        robot, world, PlannerSettings(seed=3), rng=np.random.default_rng(3)
    )
    start = robot.full_q(np.array([-0.6, 0.6, 0.0, -1.3, 0.0, 1.2, 0.0]))
    T_goal = robot.T_world_grasp(np.array([0.6, 0.6, 0.0, -1.3, 0.0, 1.2, 0.0]))
    plan = planner.plan(start, T_goal, Target.GRIPPER, Model.STANDARD)
    segment = plan.segment
    assert np.allclose(robot.T_world_grasp(segment.q_end), T_goal, atol=1e-3)
    speed = np.abs(np.diff(segment.q, axis=0)) / np.diff(segment.t)[:, None]
    assert np.all(speed <= robot.velocity_limits * 1.02)
    assert segment_problems(robot, world, segment) == []


def test_toppra_timing_starts_and_ends_at_rest_within_limits():
    path = np.array([np.zeros(7), np.r_[1.0, 0.5, np.zeros(5)], np.r_[1.0, 1.0, 0.3, np.zeros(4)]])
    v_max, a_max = np.full(7, 1.5), np.full(7, 3.0)
    timed = time_path(path, v_max, a_max)
    assert np.allclose(timed.q[0], path[0]) and np.allclose(timed.q[-1], path[-1], atol=1e-6)
    assert np.allclose(timed.qd[0], 0.0, atol=1e-6) and np.allclose(timed.qd[-1], 0.0, atol=1e-3)
    assert np.all(np.abs(timed.qd) <= v_max * 1.01)
    acc = np.diff(timed.qd, axis=0) / np.diff(timed.t)[:, None]
    assert np.all(np.abs(acc) <= a_max * 1.05)


def test_unknown_planner_error_lists_the_valid_planners():
    with pytest.raises(UnknownPlannerError) as info:
        plan_joint_path(
            lambda x: True,
            -np.ones(2),
            np.ones(2),
            np.zeros(2),
            [np.ones(2) * 0.5],
            PlannerSettings(planner="NoSuchPlanner"),
        )
    assert "RRTConnect" in info.value.valid


def test_path_constraint_holds_on_every_state_of_the_plan(robot):
    world = World(robot, [scenes.floor(), scenes.box("wall", (0.55, 0.0, 0.45), (0.3, 0.02, 0.7))])
    start = robot.full_q(np.array([-0.6, 0.6, 0.0, -1.3, 0.0, 1.2, 0.0]))
    T_goal = robot.T_world_grasp(np.array([0.6, 0.6, 0.0, -1.3, 0.0, 1.2, 0.0]))
    box = GraspPointBox(
        np.array([0.5, 0.0, 0.5]), np.array([0.5, 0.6, 0.45])
    )  # grasp point stays above z = 0.05 m
    planner = ManipulatorPlanner(
        robot, world, PlannerSettings(seed=1), rng=np.random.default_rng(1)
    )
    segment = planner.plan(start, T_goal, Target.GRIPPER, Model.STANDARD, [box]).segment
    assert all(box(robot, robot.full_q(q)) for q in segment.q)


@pytest.mark.parametrize("name", PLANNERS)
def test_every_planner_a_task_may_name_finds_a_way_around_a_wall(name):
    lower, upper = -np.ones(2), np.ones(2)
    wall = lambda x: not (abs(x[0]) < 0.05 and x[1] < 0.5)  # noqa: E731  a wall from below to y = 0.5
    start, goal = np.array([-0.5, 0.0]), np.array([0.5, 0.0])
    settings = PlannerSettings.from_config(PlannerConfig(planner=name, seed=1))
    path = plan_joint_path(wall, lower, upper, start, [goal], settings)
    assert np.allclose(path[0], start) and np.allclose(path[-1], goal)
    assert np.max(path[:, 1]) > 0.45  # over the wall's end, not through it


def test_a_task_s_planner_block_becomes_the_request_settings_field_by_field():
    config = PlannerConfig(
        planner="BITstar", iterations=77, time_limit=3.0, seed=5, pivot_speed=0.4
    )
    settings = PlannerSettings.from_config(config)
    assert (
        settings.planner,
        settings.iterations,
        settings.time_limit,
        settings.seed,
        settings.pivot_speed,
    ) == ("BITstar", 77, 3.0, 5, 0.4)


def test_the_request_settings_default_to_a_task_s_defaults():
    assert PlannerSettings.from_config(PlannerConfig()) == PlannerSettings()


def test_a_path_planned_with_the_broad_phase_is_the_path_checking_every_pair_gives(robot):
    # The broad phase only skips pairs that cannot touch, so OMPL sees the same answers, draws
    # the same samples and returns the same path, bit for bit.
    centre = robot.frame_pose(robot.full_q(scenes.HOME), robot.grasp_frame)[:3, 3]
    held = scenes.held(scenes.pose(*scenes.TOP_GRASP))
    post = scenes.box("post", tuple(centre), (0.12, 0.12, 0.6))  # in the way of the grasp point
    world = World(robot, [scenes.floor(), post], held, Clearance(robot=0.01, held_object=0.01))
    q_template = robot.full_q(scenes.HOME, 0.0, held.opening)
    arm = robot.index.arm

    def checker(collides):
        def valid(x: np.ndarray) -> bool:
            q = q_template.copy()
            q[arm] = x
            return not collides(q)

        return valid

    start, goal = scenes.HOME - [1.0, 0, 0, 0, 0, 0, 0], scenes.HOME + [1.0, 0, 0, 0, 0, 0, 0]
    args = (robot.lower, robot.upper, start, [goal], PlannerSettings(seed=3))
    broad = plan_joint_path(checker(world.in_collision), *args)
    every = plan_joint_path(checker(lambda q: bool(world.colliding_pairs(q))), *args)
    assert len(broad) > 2  # around the post, not the straight line through it
    assert np.array_equal(broad, every)
