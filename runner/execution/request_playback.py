"""Playing a planned request R_i segment by segment, with the modality of each segment (4.3.2).

The loop switches the grasp controller's modality when the reference's modality changes
(at the segment boundaries, or inside a segment with the 4.1 modality switch). After a
pivoting segment the turn the observer saw, ∫ω̂ dt, is compared with the planned change
of the virtual joint: less than half of it means the pivot did not happen.
"""

from __future__ import annotations

from typing import Callable

from runner.execution.exceptions import PivotNotHappenedFailure
from runner.execution.joint_reference import CommandState, PlannedPath, Reference
from runner.execution.stage_context import StageContext
from runner.planning.segment import PIVOTING, Segment

# FACTS: the author's planner skipped pivots under 0.05 rad; smaller planned turns are not checked.
PIVOT_CHECK_THRESHOLD = 0.05
# A pivot that turned less than this share of the planned angle did not happen [-].
PIVOT_FRACTION = 0.5
# Longest hold at the start of a pivoting segment while the force decays to f_nP [s].
DECAY_TIMEOUT = 3.0


def observed_turn(ctx: StageContext, start: float, end: float) -> float:
    """|∫ ω̂ dt| over [start, end] [rad]: the in-hand rotation the slip observer saw."""
    return abs(ctx.trace.integral("omega_hat", start, end))


def check_pivot(ctx: StageContext, segment: Segment, start: float, end: float) -> None:
    """Record the pivot angle error of a pivoting segment; PivotNotHappenedFailure if it barely turned."""
    planned = abs(segment.pivot_end - float(segment.pivot[0]))
    if segment.modality != PIVOTING or planned < PIVOT_CHECK_THRESHOLD or ctx.controller is None:
        return
    turned = observed_turn(ctx, start, end)
    ctx.add_metric("pivot", {"segment": segment.kind, "planned": planned, "observed": turned,
                             "angle_error": abs(turned - planned)})
    if turned < PIVOT_FRACTION * planned:
        raise PivotNotHappenedFailure(f"{segment.kind} turned {turned:.3f} rad of the planned {planned:.3f} rad",
                                      end, planned=planned, observed=turned)


def decay_before_pivot(ctx: StageContext, first: Reference) -> float:
    """Hold still in the pivoting modality until the force has decayed to f_nP; returns the hold [s].

    The thesis starts the arm's turn with the force already at f_nP (3.6.2); moving during the
    decay would turn the object with the gripper.
    """
    controller = ctx.controller
    if controller is None or first.modality != PIVOTING:
        return 0.0
    # Pivoting segments open a request (Algorithm 1), so the arm is at rest here.
    ctx.loop.step(first._replace(state=CommandState.at_rest(ctx.loop.command.q)))
    started = ctx.backend.time()
    ctx.loop.until(controller.ready, DECAY_TIMEOUT)
    return ctx.backend.time() - started


def play(ctx: StageContext, path: PlannedPath, reference: Callable[[float], Reference], duration: float) -> None:
    """Stream reference(τ) for τ in [0, duration] [s], checking each pivoting segment of `path` when it ends."""
    for i, spline in enumerate(path.splines):
        start, end = path.starts[i], path.starts[i + 1] if i + 1 < len(path.splines) else duration
        decay_before_pivot(ctx, reference(start))
        t_start = ctx.backend.time()
        ctx.loop.follow(lambda tau, s=start: reference(s + tau), end - start)
        check_pivot(ctx, spline.segment, t_start, ctx.backend.time())
