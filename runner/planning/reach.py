"""The arm's reach: how far a frame can get from the shoulder, the last point no arm joint moves.

Two spheres about the shoulder S. `arm_reach` bounds the frame's origin by the links' lengths up
to it. `wrist_reach` bounds the wrist centre W instead: the point where the last two joint axes
meet (on a spherical wrist like the iiwa's, joints 5-7), else a point on the last axis. W is fixed
in the grasp frame, so a pose puts it at one point, and no configuration within the limits takes
it further from S than the polyline S, joint origins, W: a pose whose W lies beyond is out of reach
whatever the orientation, and IK need not be tried (runner.planning.ik.out_of_reach).
"""

from __future__ import annotations

from functools import lru_cache
from typing import NamedTuple

import numpy as np
import pinocchio as pin

from runner.robot import Robot, rot_z

# Random arm configurations that tell a joint origin no joint moves from one that moves.
PROBES = 8
FIXED_SPREAD = 1e-9  # [m]
# Two axes closer than this meet [m]; lines closer to parallel than this never do [-].
MEET = 1e-9
PARALLEL = 1e-6


class Reach(NamedTuple):
    """A sphere about the shoulder no pose of `frame` leaves: centre (3,) [m], radius [m]."""

    shoulder: str
    centre: np.ndarray
    radius: float

    def distance(self, T_world_frame: np.ndarray) -> float:
        """Distance of a pose's position from the shoulder [m]."""
        return float(np.linalg.norm(np.asarray(T_world_frame)[:3, 3] - self.centre))


class WristReach(NamedTuple):
    """A sphere about the shoulder S (3,) [m] the wrist centre never leaves, radius [m]; the wrist
    centre W in the grasp frame (3,) [m]."""

    shoulder: str
    centre: np.ndarray
    radius: float
    w_grasp: np.ndarray

    def distance(self, T_world_grasp: np.ndarray) -> float:
        """Distance of the wrist centre from the shoulder [m] with the grasp frame at T_world_grasp."""
        T = np.asarray(T_world_grasp, float)
        return float(np.linalg.norm(T[:3, :3] @ self.w_grasp + T[:3, 3] - self.centre))

    def pivot_distance(self, T_world_pivot: np.ndarray) -> float:
        """Smallest such distance [m] over every virtual-joint angle θ, with the pivot frame at
        T_world_pivot = T_world_grasp · Rz(θ) (runner.robot): W turns on a circle about its z."""
        T = np.asarray(T_world_pivot, float)
        axis = T[:3, 2]
        v = self.centre - (T[:3, 3] + self.w_grasp[2] * axis)
        along = float(axis @ v)
        across = float(np.linalg.norm(v - along * axis))
        return float(np.hypot(across - np.linalg.norm(self.w_grasp[:2]), along))

    def grasp_pose(self, T_world_pivot: np.ndarray, theta: float) -> np.ndarray:
        """T_world_grasp (4, 4) of a pivot frame pose at virtual-joint angle theta [rad]."""
        return np.asarray(T_world_pivot, float) @ rot_z(-theta)


def _chain_points(robot: Robot, q: np.ndarray, frame: str) -> np.ndarray:
    """Origins of the n arm joints, then of `frame`, at q (n + 1, 3) [m]."""
    model, data = robot.augmented, robot.data
    pin.framesForwardKinematics(model, data, q)
    joints = [data.oMi[model.getJointId(name)].translation for name in robot.spec.arm_joints]
    return np.array([*joints, data.oMf[model.getFrameId(frame)].translation])


def _probes(robot: Robot) -> list[np.ndarray]:
    """PROBES augmented configurations, arm joints uniform within their limits (seeded)."""
    rng = np.random.default_rng(0)
    return [robot.full_q(rng.uniform(robot.lower, robot.upper)) for _ in range(PROBES)]


def _shoulder_index(points: np.ndarray, n_arm: int) -> int:
    """Index of the last joint origin that no joint moves over the probes (points (P, n + 1, 3))."""
    fixed = np.ptp(points, axis=0).max(axis=1) < FIXED_SPREAD
    return int(np.flatnonzero(fixed[:n_arm]).max(initial=0))


@lru_cache(maxsize=16)
def arm_reach(robot: Robot, frame: str) -> Reach:
    """The shoulder is the last joint origin no joint moves; the reach adds up the links beyond it."""
    probes = np.array([_chain_points(robot, q, frame) for q in _probes(robot)])
    k = _shoulder_index(probes, robot.n_arm)
    links = np.linalg.norm(np.diff(probes[0, k:], axis=0), axis=1)
    return Reach(robot.spec.arm_joints[k], probes[0, k], float(links.sum()))


def _axes(robot: Robot, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The arm joints' axes at q, world frame: a point on each (n, 3) [m], unit directions (n, 3)."""
    model, data = robot.augmented, robot.data
    last = model.getJointId(robot.spec.arm_joints[-1])
    pin.computeJointJacobians(model, data, q)
    J = pin.getJointJacobian(model, data, last, pin.WORLD)
    cols = [model.joints[model.getJointId(name)].idx_v for name in robot.spec.arm_joints]
    v, w = J[:3, cols].T, J[3:, cols].T
    w = w / np.linalg.norm(w, axis=1, keepdims=True)
    return np.cross(w, v), w  # v = p × ω at the world origin, so ω × v is a point of the axis


def _meeting_point(p: np.ndarray, u: np.ndarray) -> np.ndarray | None:
    """Where two axes (points p (2, 3), directions u (2, 3)) meet, or None when they do not."""
    c = float(u[0] @ u[1])
    if 1.0 - abs(c) < PARALLEL:
        return None
    d = p[1] - p[0]
    s = (d @ u[0] - c * (d @ u[1])) / (1.0 - c * c)
    t = (c * (d @ u[0]) - d @ u[1]) / (1.0 - c * c)
    a, b = p[0] + s * u[0], p[1] + t * u[1]
    return (a + b) / 2.0 if np.linalg.norm(a - b) < MEET else None


def _wrist(robot: Robot, q: np.ndarray) -> tuple[np.ndarray, int]:
    """The wrist centre at q (world, (3,) [m]) and how many last joints leave it in place."""
    p, u = _axes(robot, q)
    met = _meeting_point(p[-2:], u[-2:])
    if met is not None:
        return met, 2
    return _chain_points(robot, q, robot.grasp_frame)[robot.n_arm - 1], 1


def wrist_reach(robot: Robot) -> WristReach | None:
    """The wrist centre's sphere about the shoulder (None: the wrist moves in the grasp frame),
    computed once per robot and kept in its `reaches`."""
    if "wrist" not in robot.reaches:
        robot.reaches["wrist"] = _wrist_reach(robot)
    return robot.reaches["wrist"]


def _wrist_reach(robot: Robot) -> WristReach | None:
    """wrist_reach, computed: the polyline shoulder, joint origins, wrist centre, over the probes."""
    points, in_grasp, lengths = [], [], []
    for q in _probes(robot):
        chain = _chain_points(robot, q, robot.grasp_frame)
        W, still = _wrist(robot, q)
        T = robot.frame_pose(q, robot.grasp_frame)
        in_grasp.append(T[:3, :3].T @ (W - T[:3, 3]))
        points.append(chain)
        lengths.append((chain, W, still))
    k = _shoulder_index(np.array(points), robot.n_arm)
    chain, W, still = lengths[0]
    polyline = np.vstack([chain[k : robot.n_arm - still], W])
    if np.ptp(np.array(in_grasp), axis=0).max() > FIXED_SPREAD:
        return None
    radius = float(np.linalg.norm(np.diff(polyline, axis=0), axis=1).sum())
    return WristReach(robot.spec.arm_joints[k], chain[k], radius, in_grasp[0])
