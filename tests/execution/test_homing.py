"""Homing between jobs: a planned, timed, collision-checked path back to home, planned with the
task's own planner settings."""

from __future__ import annotations

import numpy as np
import pytest

from runner.config.task import PlannerConfig
from runner.execution.homing import home_segment
from runner.planning.exceptions import NoPathError, UnknownPlannerError
from runner.planning.motion_planner import PlannerSettings
from runner.robot import Robot
from runner.world import World
from tests.planning import scenes
from tests.shipped import shipped_robot

OPENING = 0.04  # [m]


@pytest.fixture(scope="module")
def robot() -> Robot:
    return shipped_robot()


@pytest.fixture(scope="module")
def walled(robot) -> tuple[World, np.ndarray]:
    """A world whose block stands where the straight joint line from q_from to home sweeps the hand."""
    q_from, midway = scenes.HOME.copy(), scenes.HOME.copy()
    q_from[0] += 1.2
    midway[0] += 0.6
    block = scenes.box("block", tuple(robot.T_world_grasp(midway)[:3, 3]), (0.15, 0.15, 0.15))
    return World(robot, [scenes.floor(), block]), q_from


def test_already_home_needs_no_move(robot):
    world = World(robot, [scenes.floor()])
    assert (
        home_segment(robot, world, scenes.HOME + 1e-4, scenes.HOME, OPENING, PlannerSettings())
        is None
    )


def test_homing_around_a_block_ends_at_home_without_touching_it(robot, walled):
    world, q_from = walled
    settings = PlannerSettings.from_config(PlannerConfig(seed=3))
    segment = home_segment(robot, world, q_from, scenes.HOME, OPENING, settings)
    assert np.allclose(segment.q[0], q_from) and np.allclose(segment.q[-1], scenes.HOME, atol=1e-6)
    assert not any(world.in_collision(robot.full_q(q, 0.0, OPENING)) for q in segment.q)


def test_homing_plans_with_the_planner_it_is_given(robot, walled):
    world, q_from = walled
    with pytest.raises(UnknownPlannerError, match="NoSuchPlanner"):
        home_segment(
            robot, world, q_from, scenes.HOME, OPENING, PlannerSettings(planner="NoSuchPlanner")
        )


def test_homing_keeps_to_the_iteration_budget_it_is_given(robot, walled):
    world, q_from = walled
    settings = PlannerSettings.from_config(PlannerConfig(iterations=1))
    with pytest.raises(NoPathError):
        home_segment(robot, world, q_from, scenes.HOME, OPENING, settings)
