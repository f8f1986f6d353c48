"""Joint path that moves a frame along the SE(3) geodesic between two poses (IK continuation)."""

from __future__ import annotations

from typing import Callable

import numpy as np
import pinocchio as pin

from runner.planning.exceptions import NoPathError, UnreachablePoseError
from runner.planning.ik import IKSettings, solve_ik
from runner.robot import Robot

# Largest rotation [rad] / translation [m] of the frame between two IK waypoints.
ANGLE_STEP = 0.05
LINEAR_STEP = 0.01
# An IK waypoint further than this from the previous one means the arm jumped branches [rad].
MAX_JOINT_JUMP = 0.3


def geodesic(T_start: np.ndarray, T_goal: np.ndarray, n: int) -> list[np.ndarray]:
    """n+1 poses T_start · exp(s · log(T_start^-1 T_goal)), s in [0, 1]."""
    A = pin.SE3(T_start)
    twist = pin.log6(A.actInv(pin.SE3(T_goal)))
    return [(A * pin.exp6(twist * (k / n))).homogeneous for k in range(n + 1)]


def steps_needed(T_start: np.ndarray, T_goal: np.ndarray) -> int:
    """Number of waypoints so each step stays under ANGLE_STEP and LINEAR_STEP."""
    twist = pin.log6(pin.SE3(T_start).actInv(pin.SE3(T_goal)))
    return max(int(np.ceil(max(np.linalg.norm(twist.angular) / ANGLE_STEP,
                               np.linalg.norm(twist.linear) / LINEAR_STEP))), 1)


def cartesian_path(robot: Robot, frame: str, q0: np.ndarray, T_goal: np.ndarray, active: np.ndarray,
                   valid: Callable[[np.ndarray], bool], settings: IKSettings = IKSettings()) -> np.ndarray:
    """Augmented joint path [n, nq] following the geodesic from the current pose of `frame` to T_goal."""
    T_start = robot.frame_pose(q0, frame)
    path = [q0]
    for T in geodesic(T_start, T_goal, steps_needed(T_start, T_goal))[1:]:
        q = solve_ik(robot, frame, T, path[-1], active, settings)
        if q is None:
            raise UnreachablePoseError(frame, T)
        if np.max(np.abs(q[active] - path[-1][active])) > MAX_JOINT_JUMP or not valid(q):
            raise NoPathError("cartesian path", 0.0)
        path.append(q)
    return np.array(path)
