"""Playing a planned request R_i segment by segment, with the modality of each segment (4.3.2).

The loop switches the grasp controller's modality when the reference's modality changes
(at the segment boundaries, or inside a segment with the 4.1 modality switch). After a
pivoting segment the object's residual angle from vertical is compared with the planned change
of the virtual joint: an object still hanging off vertical by more than half of the planned
turn (judged from the gravity torque the pads carry) did not pivot.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np

from runner.execution.exceptions import PivotNotHappenedFailure
from runner.execution.joint_reference import CommandState, PlannedPath, Reference
from runner.planning.segment import PIVOTING, Segment

if TYPE_CHECKING:
    from runner.execution.stage_context import JobStageContext as StageContext

# FACTS: the author's planner skipped pivots under 0.05 rad; smaller planned turns are not checked.
PIVOT_CHECK_THRESHOLD = 0.05
# A pivot that turned less than this share of the planned angle did not happen [-].
PIVOT_FRACTION = 0.5
# The hanging check averages the last samples of a pivoting segment over this window [s].
SETTLE_WINDOW = 0.05
# Segment.kind of Algorithm 1's vertical object pivot (the arm holds still while the object swings).
OBJECT_PIVOT_KIND = "vertical_object_pivot"
# Longest hold at the start of a pivoting segment while the force decays to f_nP [s].
DECAY_TIMEOUT = 3.0


def hanging_error(ctx: StageContext, end: float) -> float:
    """Angle [rad] by which the object hangs off vertical at `end` [s]: sin φ = |τ_n| / (f_t d).

    A pivot of Algorithm 1 ends with the CoM below the grasp point (4.1), where gravity makes no
    torque about the grasp axis. If the object turned with the fingers instead, the pads carry
    the gravity torque f_t d sin φ of the angle φ it is off; f_t [N] is the in-plane load the
    fingers measure, d [m] the CoM's distance from the grasp axis (the product's estimate).
    """
    _, tau_n = ctx.trace.signal("tau_n", end - SETTLE_WINDOW, end)
    _, f_t = ctx.trace.signal("f_t", end - SETTLE_WINDOW, end)
    d = float(np.linalg.norm(ctx.held.com_grasp0[:2]))
    if len(tau_n) == 0 or d <= 0.0:
        return 0.0
    return float(
        np.arcsin(min(1.0, abs(float(np.mean(tau_n))) / max(float(np.mean(f_t)) * d, 1e-9)))
    )


def check_pivot(ctx: StageContext, segment: Segment, start: float, end: float) -> None:
    """Record the pivot angle error of a pivoting segment; PivotNotHappenedFailure if it barely turned."""
    planned = abs(segment.pivot_end - float(segment.pivot[0]))
    if segment.modality != PIVOTING or planned < PIVOT_CHECK_THRESHOLD or ctx.controller is None:
        return
    error = hanging_error(ctx, end)
    observer = abs(ctx.trace.integral("omega_hat", start, end))
    ctx.add_metric(
        "pivot",
        {
            "segment": segment.kind,
            "start": start,
            "end": end,
            "planned": planned,
            "angle_error": error,
            "observed": max(planned - error, 0.0),
            "observer_turn": observer,
        },
    )
    if error > (1.0 - PIVOT_FRACTION) * planned:
        raise PivotNotHappenedFailure(
            f"{segment.kind}: the object hangs {error:.3f} rad off vertical after a "
            f"planned turn of {planned:.3f} rad",
            end,
            planned=planned,
            angle_error=error,
        )


def decay_before_pivot(ctx: StageContext, first: Reference) -> float:
    """Hold still in the pivoting modality until the force has decayed to f_nP; returns the hold [s].

    The thesis starts the arm's turn with the force already at f_nP (3.6.2); moving during the
    decay would turn the object with the gripper. An object pivot (3.6.1) is the decay itself:
    its segment holds the arm still anyway, and the swing is awaited after it (`play`).
    """
    controller = ctx.controller
    if controller is None or first.modality != PIVOTING or first.maneuver == OBJECT_PIVOT_KIND:
        return 0.0
    # Pivoting segments open a request (Algorithm 1), so the arm is at rest here.
    ctx.loop.step(first._replace(state=CommandState.at_rest(ctx.loop.command.q)))
    started = ctx.backend.time()
    ctx.loop.until(controller.ready, DECAY_TIMEOUT)
    return ctx.backend.time() - started


def hand_back_after(ctx: StageContext, segment: Segment, following: Reference) -> None:
    """Hold still after a pivoting segment until the controller has handed back (ready).

    An object pivot hands back once f_nP is reached (3.6.1). A gripper pivot followed by slipping
    avoidance hands back once the object has stopped turning in the fingers (the controller's
    settling): the switch is made here with the arm at rest, so the next motion never starts
    while the force is still at f_nP. A gripper pivot followed by pivoting goes straight on.
    """
    controller = ctx.controller
    if controller is None or segment.modality != PIVOTING:
        return
    if segment.kind != OBJECT_PIVOT_KIND:
        if following.modality == PIVOTING:
            return
        ctx.loop.step(following._replace(state=CommandState.at_rest(ctx.loop.command.q)))
    ctx.loop.until(controller.ready, DECAY_TIMEOUT)


def play(
    ctx: StageContext, path: PlannedPath, reference: Callable[[float], Reference], duration: float
) -> None:
    """Stream reference(τ) for τ in [0, duration] [s], checking each pivoting segment of `path` when it ends."""
    for i, spline in enumerate(path.splines):
        start, end = path.starts[i], path.starts[i + 1] if i + 1 < len(path.splines) else duration
        decay_before_pivot(ctx, reference(start))
        t_start = ctx.backend.time()
        ctx.loop.follow(lambda tau, s=start: reference(s + tau), end - start)
        hand_back_after(ctx, spline.segment, reference(end))
        check_pivot(ctx, spline.segment, t_start, ctx.backend.time())
