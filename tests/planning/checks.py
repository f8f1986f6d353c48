"""Independent dense re-check of planned segments, used by the planning tests."""

from __future__ import annotations

import numpy as np

from runner.planning.segment import Segment
from runner.planning.trajectory_check import dense_samples
from runner.robot import PIVOT_SPEED, Robot
from runner.world import World


def segment_problems(
    robot: Robot, world: World, segment: Segment, step: float = 0.005
) -> list[str]:
    """What is wrong with a segment re-checked at `step` [rad]: collisions, position or speed limits."""
    problems = []
    x = np.c_[segment.q, segment.pivot]  # (n, 8)
    if np.any(segment.q < robot.lower - 1e-6) or np.any(segment.q > robot.upper + 1e-6):
        problems.append("joint position limit")
    if len(segment.t) > 1:
        speed = np.abs(np.diff(x, axis=0)) / np.diff(segment.t)[:, None]
        if np.any(speed[:, :7] > robot.velocity_limits * 1.05):
            problems.append("joint speed limit")
        if np.any(speed[:, 7] > PIVOT_SPEED * 1.05):
            problems.append("pivot speed limit")
    opening = world.held.opening if world.held is not None else 0.04
    for t, xi in zip(*dense_samples(segment.t, x, step)):
        if world.in_collision(robot.full_q(xi[:7], xi[7], opening)):
            problems.append(f"collision at t={t:.3f} s")
            break
    return problems
