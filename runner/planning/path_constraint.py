"""Path constraints c_t of Algorithm 1: predicates every state of a path must satisfy."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from runner.robot import Robot


class PathConstraint(Protocol):
    """A state predicate on the augmented configuration q."""

    def __call__(self, robot: Robot, q: np.ndarray) -> bool: ...


@dataclass(frozen=True, eq=False)
class GraspPointBox:
    """The grasp point stays inside an axis-aligned box: centre (3,) and half extents (3,) [m]."""

    centre: np.ndarray
    half_extents: np.ndarray

    def __call__(self, robot: Robot, q: np.ndarray) -> bool:
        """Whether the grasp point of q lies in the box."""
        p = robot.frame_pose(q, robot.grasp_frame)[:3, 3]
        return bool(np.all(np.abs(p - self.centre) <= self.half_extents))


@dataclass(frozen=True, eq=False)
class GraspAxisTilt:
    """The grasp z-axis stays within max_tilt [rad] of the horizontal plane (object can hang)."""

    max_tilt: float

    def __call__(self, robot: Robot, q: np.ndarray) -> bool:
        """Whether the grasp axis of q is near horizontal."""
        z = robot.frame_pose(q, robot.grasp_frame)[:3, 2]
        return bool(abs(np.arcsin(np.clip(z[2], -1.0, 1.0))) <= self.max_tilt)


def all_satisfied(constraints: Sequence[PathConstraint], robot: Robot, q: np.ndarray) -> bool:
    """Conjunction of the constraints at q."""
    return all(c(robot, q) for c in constraints)
