"""Inverse kinematics: damped least squares on Pinocchio frame Jacobians, with random restarts.

A redundant arm (more active joints than the 6 pose constraints) has a self-motion: the null
space of the frame Jacobian. There DLS runs a second task (Liégeois' gradient projection) that
pushes every joint out of a zone `limit_zone` [rad] wide inside its limits, so a solution keeps
a margin a later pose correction (visual servoing moves the grasp by ~1 cm, a few degrees) can use.
Joints outside the zone feel nothing: mid-range solutions are those of plain DLS.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
import pinocchio as pin
from numpy.linalg import _umath_linalg

from runner.planning.reach import wrist_reach
from runner.robot import PIVOT_FRAME, Robot

# Slack of the reach reject [m]: a pose DLS accepts is off by < tolerance in |log6|, which moves
# the wrist centre by well under a millimetre.
REACH_SLACK = 1e-3
# A DLS step off the pose that moves no joint by more than this [rad] sits at a fixed point of the
# iteration (a local minimum of the damped error, or a limit it pushes into): the iterations left
# would stay there and end unsolved, so the solve ends at once. Converging solves take steps
# orders of magnitude larger until they reach the tolerance.
STALL_STEP = 1e-10


@dataclass(frozen=True)
class IKSettings:
    """DLS parameters: damping [-], tolerance on |log6| [m, rad], iterations, restarts,
    distinctness [rad]; and the limit task of a redundant arm (off by default): the zone inside
    each limit it acts in [rad] (0: off), its gain [-], the extra iterations it may take once the
    pose is reached."""

    damping: float = 1e-4
    tolerance: float = 1e-4
    iterations: int = 80
    restarts: int = 40
    solutions: int = 6
    min_distance: float = 0.4
    limit_zone: float = 0.0
    limit_gain: float = 0.5
    limit_iterations: int = 20


# The limit task as the gripper-goal requests R1-R3 use it: a goal joint closer than 0.5 rad to a
# limit is pushed out along the self-motion.
MARGIN_IK = IKSettings(limit_zone=0.5, limit_gain=0.5)
# Interpolated moves at execution keep plain DLS: the margin is planned in (MARGIN_IK on R1-R3 over
# the pose spread); a limit push while following drifted a new product's lift off its planned
# self-motion into a shelf's side panel (tests/examples/test_new_product.py).


class JointMargin(NamedTuple):
    """Smallest distance of a configuration's joints to their limits [rad], which joint (0-based)."""

    margin: float
    joint: int


def joint_margin(q: np.ndarray, lower: np.ndarray, upper: np.ndarray) -> JointMargin:
    """Smallest min(q − lower, upper − q) over the joints of q (n,) [rad] and its index."""
    m = np.minimum(np.asarray(q) - lower, upper - np.asarray(q))
    return JointMargin(float(m.min()), int(m.argmin()))


def limit_push(q: np.ndarray, lower: np.ndarray, upper: np.ndarray, zone: float) -> np.ndarray:
    """Joint velocity direction (n,) out of the zone [rad] inside each limit; zero outside it."""
    up = np.maximum(zone - (q - lower), 0.0)
    down = np.maximum(zone - (upper - q), 0.0)
    return up - down


class _Problem(NamedTuple):
    """What every DLS step of one solve shares: the frame, the target, the active coordinates (a
    slice when they are one ascending run), their limits [rad], the damping matrix λI (6, 6) and
    whether the limit task is on (with its zone [rad] and gain [-])."""

    frame_id: int
    target: pin.SE3
    active: slice | np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    damping: np.ndarray
    limit_task: bool
    zone: float
    gain: float


def _columns(active: np.ndarray) -> slice | np.ndarray:
    """`active` as a slice when it is one ascending run (indexing then takes a view, not a copy,
    of the same numbers), else the index array itself."""
    listed = np.asarray(active).tolist()  # a list compares faster than arrays on a few indices
    if listed and listed == list(range(listed[0], listed[0] + len(listed))):
        return slice(listed[0], listed[0] + len(listed))
    return np.asarray(active)


def _problem(
    robot: Robot, frame: str, T: np.ndarray, active: np.ndarray, settings: IKSettings
) -> _Problem:
    """The shared part of a solve, computed once (the same numbers each step used to compute)."""
    model = robot.augmented
    return _Problem(
        model.getFrameId(frame),
        pin.SE3(np.asarray(T, float)),
        _columns(active),
        model.lowerPositionLimit[active],
        model.upperPositionLimit[active],
        settings.damping * np.eye(6),
        settings.limit_zone > 0.0 and len(active) > 6,
        settings.limit_zone,
        settings.limit_gain,
    )


def _inverse(A: np.ndarray) -> np.ndarray:
    """np.linalg.inv of a square float matrix without its checks: the same LAPACK call and numbers,
    a third of the time on the 6×6 a DLS step inverts."""
    inverse: np.ndarray = _umath_linalg.inv(A, signature="d->d")
    return inverse


class _Step(NamedTuple):
    """One DLS step: the next configuration, the pose error |log6| [m, rad] before it, whether the
    limit task acted, and the largest joint move of the step [rad]."""

    q: np.ndarray
    error: float
    pushing: bool
    moved: float


def _step(robot: Robot, q: np.ndarray, p: _Problem) -> _Step:
    """One DLS step on the active coordinates and the limit task.

    It works with A = −J (J the Jacobian of log6 of the error): negation is exact, so JJᵀ = AAᵀ,
    −J⁺ = Aᵀ(AAᵀ + λI)⁻¹ and J⁺(J v) = (−J⁺)(A v) bit for bit, two negations fewer a step.
    """
    model, data, cols = robot.augmented, robot.data, p.active
    # the joints, then this frame alone: framesForwardKinematics would place every frame
    pin.forwardKinematics(model, data, q)
    iMd = pin.updateFramePlacement(model, data, p.frame_id).actInv(p.target)
    err = pin.log6(iMd).vector
    J = pin.computeFrameJacobian(model, data, q, p.frame_id, pin.LOCAL)[:, cols]
    A = np.dot(pin.Jlog6(iMd.inverse()), J)  # np.dot: the BLAS calls of @, less dispatch
    AAt = np.dot(A, A.T)
    AAt += p.damping
    minus_pinv = np.dot(A.T, _inverse(AAt))
    dq = np.dot(minus_pinv, err)
    q_active = q[cols]
    pushing = p.limit_task and _limit_task(q_active, dq, A, minus_pinv, p)
    q_next = q.copy()
    new = q_next[cols]  # a view of q_next when the active coordinates are a slice
    new += dq
    np.minimum(np.maximum(new, p.lower, out=new), p.upper, out=new)
    if not isinstance(cols, slice):
        q_next[cols] = new
    moved = np.subtract(new, q_active, out=dq)
    largest = max(np.abs(moved, out=moved).tolist())  # builtin max: no reduction dispatch
    return _Step(q_next, math.sqrt(err.dot(err)), pushing, largest)  # = np.linalg.norm(err)


def _limit_task(
    q: np.ndarray, dq: np.ndarray, A: np.ndarray, minus_pinv: np.ndarray, p: _Problem
) -> bool:
    """Adds the limit task's null-space step to dq (in place); whether it pushed (> 1e-4 rad).

    With every joint outside the zone the push is exactly zero, and so is its projection: only
    its +0.0 is added (it turns a −0.0 into +0.0, as the full projection would).
    """
    if min((q - p.lower).tolist()) >= p.zone and min((p.upper - q).tolist()) >= p.zone:
        dq += 0.0
        return False  # zone − (q − lower) <= 0 exactly when q − lower >= zone, so push = 0
    push = p.gain * limit_push(q, p.lower, p.upper, p.zone)
    dq += push - np.dot(minus_pinv, np.dot(A, push))  # (I − J⁺J) push
    return bool(np.abs(push).max(initial=0.0) > 1e-4)


def solve_ik(
    robot: Robot,
    frame: str,
    T_world_target: np.ndarray,
    q_seed: np.ndarray,
    active: np.ndarray,
    settings: IKSettings = IKSettings(),
) -> np.ndarray | None:
    """A configuration (augmented q) placing `frame` at T_world_target, or None if DLS stalls.

    Once the pose is reached with a joint inside its limit zone, up to `limit_iterations` more
    steps let the limit task move the self-motion; the last configuration on the pose is returned.
    A solve stalled off the pose (STALL_STEP) ends unsolved before its iterations run out.
    """
    if out_of_reach(robot, frame, T_world_target, q_seed, active):
        return None  # what the iterations would end with, at once
    return _solve(robot, q_seed, _problem(robot, frame, T_world_target, active, settings), settings)


class FrameIK:
    """solve_ik of one frame over one set of active coordinates for many targets (an interpolated
    move's samples): what a solve shares but its target is built once, not per target, so each
    solve(T, seed) is solve_ik(robot, frame, T, seed, active, settings), the same numbers."""

    def __init__(
        self, robot: Robot, frame: str, active: np.ndarray, settings: IKSettings = IKSettings()
    ) -> None:
        self.robot, self.frame, self.active, self.settings = robot, frame, active, settings
        self._shared = _problem(robot, frame, np.eye(4), active, settings)

    def solve(self, T_world_target: np.ndarray, q_seed: np.ndarray) -> np.ndarray | None:
        """A configuration (augmented q) placing the frame at T_world_target (4, 4), or None."""
        robot, frame, active = self.robot, self.frame, self.active
        if out_of_reach(robot, frame, T_world_target, q_seed, active):
            return None
        problem = self._shared._replace(target=pin.SE3(np.asarray(T_world_target, float)))
        return _solve(robot, q_seed, problem, self.settings)


def _solve(
    robot: Robot, q_seed: np.ndarray, problem: _Problem, settings: IKSettings
) -> np.ndarray | None:
    """solve_ik's iterations on a pose within reach, from q_seed (augmented q)."""
    q, reached, extra = q_seed.copy(), None, 0
    for i in range(settings.iterations + settings.limit_iterations):
        step = _step(robot, q, problem)
        if step.error < settings.tolerance:
            if not step.pushing:
                return step.q
            reached, extra = q, extra + 1
            if extra > settings.limit_iterations:
                return reached
        elif reached is None and (i + 1 >= settings.iterations or step.moved <= STALL_STEP):
            return None
        q = step.q
    return reached


def _random_seed(
    robot: Robot, q_template: np.ndarray, active: np.ndarray, rng: np.random.Generator, attempt: int
) -> np.ndarray:
    """Restart seed: alternately near q_template (0.5 rad spread) and uniform within the limits."""
    model = robot.augmented
    lo, hi = model.lowerPositionLimit[active], model.upperPositionLimit[active]
    q = q_template.copy()
    near = q_template[active] + rng.normal(0.0, 0.5, len(active))
    q[active] = np.clip(near, lo, hi) if attempt % 2 else rng.uniform(lo, hi)
    return q


def out_of_reach(
    robot: Robot, frame: str, T_world_target: np.ndarray, q_template: np.ndarray, active: np.ndarray
) -> bool:
    """Whether no configuration within the limits puts `frame` at T_world_target: its wrist centre
    lies beyond the arm's reach (runner.planning.reach); False when the bound does not apply (a
    frame other than the grasp or pivot frame, an arm joint held fixed)."""
    reach = wrist_reach(robot)
    if reach is None or not set(robot.index.arm) <= set(active):
        return False
    if frame == robot.grasp_frame:
        distance = reach.distance(T_world_target)
    elif frame == PIVOT_FRAME and robot.index.pivot in active:
        distance = reach.pivot_distance(T_world_target)
    elif frame == PIVOT_FRAME:
        distance = reach.distance(reach.grasp_pose(T_world_target, q_template[robot.index.pivot]))
    else:
        return False
    return distance > reach.radius + REACH_SLACK


def ik_solutions(
    robot: Robot,
    frame: str,
    T_world_target: np.ndarray,
    q_template: np.ndarray,
    active: np.ndarray,
    rng: np.random.Generator,
    settings: IKSettings = IKSettings(),
) -> list[np.ndarray]:
    """Distinct IK solutions (augmented q), the first seeded from q_template, sorted by distance to it.

    A pose out of reach gets none at once; its restarts' seeds are still drawn, so rng continues
    with the numbers it would have after the futile restarts (the same plans follow).
    """
    if out_of_reach(robot, frame, T_world_target, q_template, active):
        for attempt in range(1, settings.restarts):
            _random_seed(robot, q_template, active, rng, attempt)
        return []
    found: list[np.ndarray] = []
    # one problem for every restart, and no reach check again: a seed differs from q_template
    # only in the active coordinates, so the check would answer as above
    problem = _problem(robot, frame, T_world_target, active, settings)
    for attempt in range(settings.restarts):
        seed = q_template if attempt == 0 else _random_seed(robot, q_template, active, rng, attempt)
        q = _solve(robot, seed, problem, settings)
        if q is not None and all(
            np.linalg.norm(q[active] - f[active]) > settings.min_distance for f in found
        ):
            found.append(q)
        if len(found) >= settings.solutions:
            break
    return sorted(found, key=lambda q: float(np.linalg.norm(q[active] - q_template[active])))
