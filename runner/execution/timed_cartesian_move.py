"""Interpolated grasp-frame moves (4.8): linear in translation, slerp in rotation, IK per sample.

The time law is the quintic s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ so the move starts and ends at rest with
zero acceleration (the thesis does not say; a linear time law would jump the joint velocity).

The execution-time Cartesian move, apart on purpose from the planner's
(runner.planning.geodesic_path): this one is timed (one IK per time sample, a C2 spline the
control loop streams), moves the grasp frame with the arm joints from where the arm is *now*
(after the servo's correction, so it cannot be planned ahead), steers the redundancy towards
the planned configuration, and checks no collisions (a caller that needs it checks the samples,
as the push does). The planner's is untimed, moves any frame (also with the virtual pivot
joint), checks every waypoint's validity and refuses branch jumps. For a move at fixed
orientation (approach, lift, retreat) both pose curves are the same straight line.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from scipy.interpolate import CubicSpline
from scipy.spatial.transform import Rotation, Slerp

from runner.execution.exceptions import ExecutionError
from runner.planning.ik import FrameIK, IKSettings
from runner.robot import Robot

SAMPLE_STEP = 0.02  # IK samples of the pose path every [s]
MIN_DURATION = 0.2  # shortest interpolated move [s]


AT_LIMIT = 0.05  # a joint this close to a limit at the last solved sample stalled the IK [rad]


class InterpolationError(ExecutionError):
    """IK lost the interpolated pose path (out of reach, or a joint limit).

    fraction [-] of the path solved; target: the goal position [m]; joint / margin [rad]: the arm
    joint nearest its limit at the last solved sample and its distance to it (joint None when
    none is within AT_LIMIT).
    """

    def __init__(
        self,
        fraction: float,
        T_world_target: np.ndarray,
        joint: str | None = None,
        margin: float | None = None,
    ) -> None:
        self.target = np.round(T_world_target[:3, 3], 3).tolist()
        at = f"; joint {joint} {margin:.3f} rad from its limit" if joint is not None else ""
        super().__init__(
            f"IK failed {fraction:.0%} along the interpolated move to {self.target} m{at}"
        )
        self.fraction, self.joint, self.margin = fraction, joint, margin


def limit_margin(robot: Robot, q: np.ndarray) -> tuple[int, float]:
    """(arm joint index, distance [rad]) of the arm joint of q (n,) nearest one of its limits."""
    margins = np.minimum(np.asarray(q) - robot.lower, robot.upper - np.asarray(q))
    k = int(np.argmin(margins))
    return k, float(margins[k])


def lost(
    robot: Robot, fraction: float, T_world_goal: np.ndarray, q: np.ndarray
) -> InterpolationError:
    """The error of an IK lost at `fraction` after solving q (n,), naming a joint at its limit."""
    k, margin = limit_margin(robot, q)
    if margin > AT_LIMIT:
        return InterpolationError(fraction, T_world_goal)
    return InterpolationError(fraction, T_world_goal, robot.spec.arm_joints[k], margin)


def time_law(tau: np.ndarray) -> np.ndarray:
    """Quintic s(τ) for τ in [0, 1]: s(0)=0, s(1)=1, zero s', s'' at both ends."""
    return tau**3 * (10.0 - 15.0 * tau + 6.0 * tau * tau)


def interpolate_poses(T_start: np.ndarray, T_goal: np.ndarray, s: np.ndarray) -> np.ndarray:
    """Poses (n, 4, 4) at path parameters s (n,) in [0, 1]: p linear, R by slerp (4.8)."""
    slerp = Slerp([0.0, 1.0], Rotation.from_matrix(np.stack([T_start[:3, :3], T_goal[:3, :3]])))
    T = np.tile(np.eye(4), (len(s), 1, 1))
    T[:, :3, :3] = slerp(np.clip(s, 0.0, 1.0)).as_matrix()
    T[:, :3, 3] = T_start[:3, 3] + np.outer(s, T_goal[:3, 3] - T_start[:3, 3])
    return T


def move_duration(
    T_start: np.ndarray, T_goal: np.ndarray, speed: float, angular_speed: float
) -> float:
    """Duration [s] so the peak speeds of the quintic law (1.875 × mean) stay under speed [m/s], angular_speed [rad/s]."""
    distance = float(np.linalg.norm(T_goal[:3, 3] - T_start[:3, 3]))
    angle = float(Rotation.from_matrix(T_start[:3, :3].T @ T_goal[:3, :3]).magnitude())
    return max(1.875 * max(distance / speed, angle / angular_speed), MIN_DURATION)


class JointMove(NamedTuple):
    """A timed joint path: t (m,) [s], q (m, n) [rad] (n arm joints) and its C2 spline."""

    t: np.ndarray
    q: np.ndarray
    spline: CubicSpline

    @property
    def duration(self) -> float:
        """[s]."""
        return float(self.t[-1])


def interpolated_move(
    robot: Robot,
    q0: np.ndarray,
    T_world_goal: np.ndarray,
    speed: float,
    angular_speed: float,
    q_hint: np.ndarray | None = None,
    settings: IKSettings = IKSettings(),
) -> JointMove:
    """Joint path taking the grasp frame from its pose at arm q0 (n,) to T_world_goal (4,4).

    The arm is redundant: q_hint (n,), the planned configuration at (about) the goal, steers the
    self-motion. Each sample's IK is seeded by the previous solution moved by the same share of
    q_hint − q0 as the pose moved along the path, so the move ends near the plan and the later
    reconnection (4.9) has only the servoing correction to absorb, not a different elbow.
    """
    T_start = robot.T_world_grasp(q0)
    duration = move_duration(T_start, T_world_goal, speed, angular_speed)
    t = np.linspace(0.0, duration, max(int(np.ceil(duration / SAMPLE_STEP)), 2) + 1)
    s = time_law(t / duration)
    poses = interpolate_poses(T_start, T_world_goal, s)
    arm = robot.index.arm
    drift = (
        np.zeros(len(q0)) if q_hint is None else np.asarray(q_hint, float) - np.asarray(q0, float)
    )
    q_full, path = robot.full_q(q0), [np.asarray(q0, float)]
    ik = FrameIK(robot, robot.grasp_frame, arm, settings)
    for k, T in enumerate(poses[1:], start=1):
        seed = q_full.copy()
        seed[arm] += drift * (s[k] - s[k - 1])
        q_full = ik.solve(T, seed)
        if q_full is None:
            raise lost(robot, k / (len(poses) - 1), T_world_goal, path[-1])
        path.append(q_full[arm].copy())
    q = np.array(path)
    return JointMove(t, q, CubicSpline(t, q, axis=0, bc_type="clamped"))
