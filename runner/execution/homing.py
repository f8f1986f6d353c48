"""Back to the home configuration between jobs: every job's R1 is planned from home (4.5)."""

from __future__ import annotations

import numpy as np

from runner.planning.manipulator_planner import ManipulatorPlanner
from runner.planning.motion_planner import PlannerSettings
from runner.planning.segment import SLIPPING_AVOIDANCE, Segment, constant_segment
from runner.robot import Robot
from runner.world import World

AT_HOME = 1e-3  # [rad]


def home_segment(
    robot: Robot,
    world: World,
    q_from: np.ndarray,
    q_home: np.ndarray,
    opening: float,
    settings: PlannerSettings,
) -> Segment | None:
    """A planned, timed, collision-checked path q_from -> q_home (None when already there)."""
    if float(np.abs(np.asarray(q_from) - q_home).max()) < AT_HOME:
        return None
    planner = ManipulatorPlanner(robot, world, settings, rng=np.random.default_rng(settings.seed))
    start, goal = robot.full_q(q_from, 0.0, opening), robot.full_q(q_home, 0.0, opening)
    arm = robot.index.arm
    path = planner.plan_path(start, [goal], arm)
    timed = planner.timed(path, planner.validity(start, arm))
    return constant_segment(
        "home", timed.t, timed.q, np.zeros(len(timed.t)), SLIPPING_AVOIDANCE, 0.0
    )
