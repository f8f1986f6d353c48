"""Joint path that moves a frame along the SE(3) geodesic between two poses (IK continuation).

The planner's Cartesian path, apart on purpose from the execution-time move
(runner.execution.timed_cartesian_move): this one is geometric (waypoints ANGLE_STEP,
LINEAR_STEP apart, untimed: the planner times the whole request with TOPPRA afterwards), moves
any frame with any active joints (the augmented model's virtual pivot too), checks each
waypoint's validity (collisions, path constraints) and refuses a jump to another IK branch,
so a pivot or retreat it returns is collision-free. The execution-time move is timed per sample
from the arm's measured start and checks no collisions. With a rotation the pose curves differ
(here the screw motion exp(s log(T_start⁻¹ T_goal)), there linear + slerp as 4.8 states); at
fixed orientation both are the same straight line.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pinocchio as pin

from runner.planning.exceptions import ConstrainedPathError
from runner.planning.ik import IKSettings, solve_ik
from runner.robot import Robot

# Largest rotation [rad] / translation [m] of the frame between two IK waypoints.
ANGLE_STEP = 0.05
LINEAR_STEP = 0.01
# An IK waypoint further than this from the previous one means the arm jumped branches [rad].
MAX_JOINT_JUMP = 0.3
CONTINUATION_RESEEDS = 10


def geodesic(T_start: np.ndarray, T_goal: np.ndarray, n: int) -> list[np.ndarray]:
    """n+1 poses T_start · exp(s · log(T_start^-1 T_goal)), s in [0, 1]."""
    A = pin.SE3(T_start)
    twist = pin.log6(A.actInv(pin.SE3(T_goal)))
    return [(A * pin.exp6(twist * (k / n))).homogeneous for k in range(n + 1)]


def steps_needed(T_start: np.ndarray, T_goal: np.ndarray) -> int:
    """Number of waypoints so each step stays under ANGLE_STEP and LINEAR_STEP."""
    twist = pin.log6(pin.SE3(T_start).actInv(pin.SE3(T_goal)))
    return max(
        int(
            np.ceil(
                max(
                    np.linalg.norm(twist.angular) / ANGLE_STEP,
                    np.linalg.norm(twist.linear) / LINEAR_STEP,
                )
            )
        ),
        1,
    )


def cartesian_path(
    robot: Robot,
    frame: str,
    q0: np.ndarray,
    T_goal: np.ndarray,
    active: np.ndarray,
    valid: Callable[[np.ndarray], bool],
    settings: IKSettings = IKSettings(),
) -> np.ndarray:
    """Augmented joint path [n, nq] following the geodesic from the current pose of `frame` to T_goal.

    A waypoint that cannot be followed means no path along the constraint (ConstrainedPathError),
    not an unreachable goal: the caller may try another goal.
    """
    T_start = robot.frame_pose(q0, frame)
    rng = np.random.default_rng(0)
    path = [q0]
    poses = geodesic(T_start, T_goal, steps_needed(T_start, T_goal))
    for k, T in enumerate(poses[1:], start=1):
        q = _next_waypoint(robot, frame, T, path[-1], active, valid, settings, rng)
        if q is None:
            raise ConstrainedPathError(frame, T, (k - 1) / (len(poses) - 1))
        path.append(q)
    return np.array(path)


def _next_waypoint(
    robot: Robot,
    frame: str,
    T: np.ndarray,
    q_prev: np.ndarray,
    active: np.ndarray,
    valid: Callable[[np.ndarray], bool],
    settings: IKSettings,
    rng: np.random.Generator,
) -> np.ndarray | None:
    """IK for the next pose near q_prev (None if it cannot be followed); re-seeds get DLS off a limit."""
    for attempt in range(CONTINUATION_RESEEDS + 1):
        seed = q_prev.copy()
        if attempt:
            seed[active] += rng.normal(0.0, 0.1, len(active))
        q = solve_ik(robot, frame, T, seed, active, settings)
        if (
            q is not None
            and np.max(np.abs(q[active] - q_prev[active])) <= MAX_JOINT_JUMP
            and valid(q)
        ):
            return q
    return None
