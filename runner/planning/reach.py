"""The arm's reach: how far a frame can get from the shoulder, the last point no arm joint moves."""

from __future__ import annotations

from functools import lru_cache
from typing import NamedTuple

import numpy as np
import pinocchio as pin

from runner.robot import Robot

# Random arm configurations that tell a joint origin no joint moves from one that moves.
PROBES = 8
FIXED_SPREAD = 1e-9  # [m]


class Reach(NamedTuple):
    """A sphere about the shoulder no pose of `frame` leaves: centre (3,) [m], radius [m]."""

    shoulder: str
    centre: np.ndarray
    radius: float

    def distance(self, T_world_frame: np.ndarray) -> float:
        """Distance of a pose's position from the shoulder [m]."""
        return float(np.linalg.norm(np.asarray(T_world_frame)[:3, 3] - self.centre))


def _chain_points(robot: Robot, q: np.ndarray, frame: str) -> np.ndarray:
    """Origins of the n arm joints, then of `frame`, at q (n + 1, 3) [m]."""
    model, data = robot.augmented, robot.data
    pin.framesForwardKinematics(model, data, q)
    joints = [data.oMi[model.getJointId(name)].translation for name in robot.spec.arm_joints]
    return np.array([*joints, data.oMf[model.getFrameId(frame)].translation])


@lru_cache(maxsize=16)
def arm_reach(robot: Robot, frame: str) -> Reach:
    """The shoulder is the last joint origin no joint moves; the reach adds up the links beyond it."""
    rng = np.random.default_rng(0)
    lo, hi = robot.lower, robot.upper
    probes = np.array(
        [_chain_points(robot, robot.full_q(rng.uniform(lo, hi)), frame) for _ in range(PROBES)]
    )
    fixed = np.ptp(probes, axis=0).max(axis=1) < FIXED_SPREAD
    k = int(np.flatnonzero(fixed[: robot.n_arm]).max(initial=0))
    links = np.linalg.norm(np.diff(probes[0, k:], axis=0), axis=1)
    return Reach(robot.spec.arm_joints[k], probes[0, k], float(links.sum()))
