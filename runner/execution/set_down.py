"""Set a held product back down after a failed stage, before anything opens (issue 12, item 2).

A job that fails while the grasp controller holds the product must not drop it wherever the
hand is. The recovery keeps the grasp force, brings the arm to rest where it is, plays the
measured joint trace of the held stages backwards (slower than they were played) down to where
the fingers closed (the pick pose: the product stands on its support again), opens, and
retreats along the reversed approach. When the way back collides it holds
the product and stops, without opening. The reversed paths are checked against the planner's
collision worlds before they are streamed.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from scipy.interpolate import CubicSpline

from runner.api.ground_truth import ground_truth_of
from runner.exceptions import ShelfbotError
from runner.execution.exceptions import ObjectDroppedFailure
from runner.execution.execution_trace import ExecutionTrace
from runner.execution.joint_reference import CommandState, spline_state
from runner.execution.stage_context import JobStageContext
from runner.planning.segment import SLIPPING_AVOIDANCE

SET_DOWN = "set_down"
HELD_AND_STOPPED = "held_and_stopped"
NONE = "none"
OPEN_SPEED = 0.1  # fingers open onto the set-down product [m/s]
OPEN_TIMEOUT = 2.0  # [s]
OPENED = 1e-3  # each finger is open within this of the approach opening [m]
SETTLE = 0.3  # the set-down product settles before the fingers open [s]
KNOT_STEP = 0.02  # the reversed trace keeps one sample every [s]
# The way back takes this many times as long as the way there: the forward moves were timed at
# the arm's acceleration limits, where its position servo (no feed-forward) already lags; at
# half the speed the reversal asks a quarter of those accelerations, so it tracks its path [-].
SLOWDOWN = 2.0
REST_SPEED = 0.01  # the arm is at rest once every joint is slower than this [rad/s]
REST_TIMEOUT = 1.0  # longest wait for the arm to stop after the failure [s]


class Recovery(NamedTuple):
    """What the recovery did (SET_DOWN / HELD_AND_STOPPED / NONE) and why, for the outcome."""

    kind: str
    message: str = ""

    def details(self) -> dict[str, str]:
        """The outcome's details entries."""
        return {"recovery": self.kind, **({"recovery_note": self.message} if self.message else {})}


def held_start(trace: ExecutionTrace) -> int:
    """Index of the first arm sample since the grasp controller ran (the pick pose)."""
    if not trace.grasp_t:
        return len(trace.t) - 1
    return int(np.searchsorted(np.asarray(trace.t), trace.grasp_t[0]))


def stage_start(trace: ExecutionTrace, index: int) -> int:
    """Index of the first arm sample of the stage before the one sample `index` belongs to."""
    before = max(trace.stage[index] - 1, 0)
    return next(i for i, s in enumerate(trace.stage) if s >= before)


def reversed_path(
    trace: ExecutionTrace, q_now: np.ndarray, start: int, end: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(t [s], q (m, n) [rad], pivot (m,) [rad]) from q_now back along samples end..start."""
    t = np.asarray(trace.t[start : end + 1])
    keep = _knots(t)[::-1]
    q = np.array([q_now, *[trace.q_meas[start + i] for i in keep]])
    pivot = np.array([trace.pivot[end], *[trace.pivot[start + i] for i in keep]])
    times = np.r_[0.0, KNOT_STEP + t[-1] - t[keep]]  # q_now to the last sample: one knot step
    return SLOWDOWN * times, q, pivot


def _knots(t: np.ndarray) -> np.ndarray:
    """Indices of t kept as knots: about one every KNOT_STEP [s], both ends included."""
    picked = np.unique(np.searchsorted(t, np.arange(t[0], t[-1], KNOT_STEP)))
    return np.unique(np.r_[picked, len(t) - 1])


def blocked(ctx: JobStageContext, world: str, q: np.ndarray, pivot: np.ndarray) -> bool:
    """The path q (m, n) collides in `world` once it has left the contact it starts in."""
    free = [
        not ctx.worlds[world].in_collision(ctx.robot.full_q(qi, p, ctx.loop.opening))
        for qi, p in zip(q, pivot)
    ]
    first_free = next((i for i, f in enumerate(free) if f), len(free))
    return not all(free[first_free:])


def stream(ctx: JobStageContext, t: np.ndarray, q: np.ndarray) -> None:
    """Play the joint path q (m, n) at times t [s] through the loop, unchecked (checked before)."""
    if len(t) < 2:
        return
    spline = CubicSpline(t, q, axis=0, bc_type="clamped")
    ctx.loop.world = None
    ctx.loop.follow(lambda tau: spline_state(spline, min(tau, t[-1])), float(t[-1]))


def set_down(ctx: JobStageContext) -> Recovery:
    """Bring the held product back to its pick pose, open, retreat; hold and stop if blocked."""
    if not ctx.loop.holding:
        return Recovery(NONE)
    trace, loop = ctx.trace, ctx.loop
    first, last = held_start(trace), len(trace.t) - 1  # the held moves, up to the failure
    come_to_rest(ctx)
    t, q, pivot = reversed_path(trace, loop.command.q, first, last)
    if blocked(ctx, "holding", q, pivot):
        loop.hold(SETTLE)
        return Recovery(HELD_AND_STOPPED, "the way back to the pick pose collides")
    if loop.controller is not None:
        loop.controller.set_modality(SLIPPING_AVOIDANCE)  # no pivoting on the way back
        loop.until(loop.controller.ready, SETTLE)  # a gripper pivot hands back once settled
    stream(ctx, t, q)
    loop.hold(SETTLE)
    open_fingers(ctx)
    t, q, _ = reversed_path(trace, loop.command.q, stage_start(trace, first), first)
    stream(ctx, t, q)
    return Recovery(SET_DOWN)


def come_to_rest(ctx: JobStageContext) -> None:
    """Stop the arm where it measures now and wait (REST_TIMEOUT [s] at most) until it is still.

    A failure can come mid-move: a reversal streamed from the commanded set-point at once would
    ask the arm to turn round within one knot step; its saturated servo then overshoots the
    reversed path by tenths of a radian, swinging the held product into the scene.
    """
    loop = ctx.loop
    loop.world = None  # where the arm already is: the failed check is not asked again
    loop.command = CommandState.at_rest(ctx.joint_state().position)
    loop.until(lambda: float(np.abs(ctx.joint_state().velocity).max()) < REST_SPEED, REST_TIMEOUT)


def open_fingers(ctx: JobStageContext) -> None:
    """No more grasp control; open to the approach opening [m] (or for OPEN_TIMEOUT [s])."""
    ctx.remove_controller()
    ctx.command_gripper_velocity(OPEN_SPEED)
    wide = ctx.approach_opening - OPENED
    ctx.loop.until(lambda: ctx.gripper_state().width / 2 >= wide, OPEN_TIMEOUT)


def recover(ctx: JobStageContext | None, failure: str) -> Recovery:
    """set_down after the failure of kind `failure`, a failure on the way becoming
    HELD_AND_STOPPED with its message; NONE after a drop (nothing is held any more)."""
    if ctx is None or failure == ObjectDroppedFailure.kind:
        return Recovery(NONE)
    try:
        return set_down(ctx)
    except ShelfbotError as error:
        return Recovery(HELD_AND_STOPPED if ctx.loop.holding else NONE, str(error))


def final_product_pose(ctx: JobStageContext | None) -> list | None:
    """T_world_object (4, 4) [m] of the job's product from the backend's ground truth (report
    only; None without one)."""
    truth = ground_truth_of(ctx.backend) if ctx is not None else None
    if truth is None:
        return None
    try:
        return truth.true_product_pose(ctx.job.name).tolist()
    except ShelfbotError:
        return None
