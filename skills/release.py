"""Open the fingers and leave the product on its support."""

from __future__ import annotations

import numpy as np
from pydantic import Field

from runner.config.types import PositiveFloat, StrictModel
from runner.execution.cartesian_interpolation import interpolated_move
from runner.execution.placement import last_placement, placement_failure
from runner.execution.stage_context import StageContext, StageResult
from runner.registry import skill
from skills.interpolated_move import stream_move

RELEASED_FORCE = 0.2  # the force ramp ends here, then the fingers open [N]
OPENING_SPEED = 0.05  # [m/s]
RETREAT_SPEED = 0.05  # [m/s]


def ramp_down(ctx: StageContext, rate: float) -> None:
    """Grasp force from the last command down to RELEASED_FORCE at `rate` [N/s]; the controller stops."""
    f0 = ctx.controller.state.f_n if ctx.controller is not None else ctx.backend.gripper_state().force
    ctx.loop.controller, ctx.loop.holding = None, False
    duration = max(f0 - RELEASED_FORCE, 0.0) / rate
    end = ctx.backend.time() + duration
    while ctx.backend.time() < end - 1e-9:
        ctx.backend.command_grasp_force(RELEASED_FORCE + rate * (end - ctx.backend.time()))
        ctx.loop.hold(ctx.loop.period)


def retreat_direction(T_base_grasp: np.ndarray) -> np.ndarray:
    """Unit vector (3,) opposite to the approach axis x, made horizontal.

    After a gripper pivot the approach axis is tilted; backing off along it would sweep the
    hand into the board under or over the product, so the retreat stays level.
    """
    d = -T_base_grasp[:3, 0].copy()
    d[2] = 0.0
    n = float(np.linalg.norm(d))
    return d / n if n > 1e-6 else -T_base_grasp[:3, 0]


def retreat(ctx: StageContext, distance: float) -> None:
    """Back the grasp frame off horizontally, away from the approach axis, by `distance` [m]."""
    T = ctx.T_base_grasp()
    T_goal = T.copy()
    T_goal[:3, 3] += distance * retreat_direction(T)
    stream_move(ctx, interpolated_move(ctx.robot, ctx.loop.command.q, T_goal, RETREAT_SPEED, 0.5))


@skill("release")
class Release:
    """Ramp the grasp force down, open by `opening`, retreat along the approach axis."""

    class Params(StrictModel):
        force_rate: PositiveFloat = Field(default=2.0, description="Force ramp-down rate [N/s] (FACTS: 2 N/s).")
        opening: PositiveFloat = Field(default=0.02, description="Extra opening beyond the product width [m].")
        retreat: PositiveFloat = Field(default=0.08, description="Retreat distance along −x of the grasp frame, levelled [m].")

    def run(self, ctx: StageContext) -> StageResult:
        """Release, check where the product came to rest, retreat."""
        p, backend = ctx.params, ctx.backend
        since = backend.time()
        ramp_down(ctx, p.force_rate)
        width = 2.0 * ctx.held.opening + p.opening
        backend.command_gripper_velocity(OPENING_SPEED)
        ctx.loop.until(lambda: backend.gripper_state().width >= width, 2.0)
        backend.command_gripper_velocity(0.0)
        ctx.use_world("placed", ctx.held.opening + p.opening / 2)
        placement = last_placement(backend.events(), since)
        retreat(ctx, p.retreat)
        failure = placement_failure(ctx.job.place, placement, backend.time())
        if failure is not None:
            raise failure
        return StageResult(f"placed in {placement.get('facing')} (offset {placement.get('offset')} m, "
                           f"tilt {placement.get('tilt', float('nan')):.3f} rad)", {"placement": placement})

