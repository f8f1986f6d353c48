"""Exponential reconnection of the commanded trajectory onto the planned one, eq. (4.9)."""

from typing import Literal

from pydantic import Field

from runner.config.types import PositiveFloat, StrictModel
from runner.execution.joint_reference import PlannedPath, Reference
from runner.execution.reconnection import ExponentialReconnection
from runner.execution.request_playback import play
from runner.execution.stage_context import StageContext, StageResult
from runner.registry import skill


@skill("reconnect")
class Reconnect:
    """q(t) = (q_l − q̂(t)) e^(−α(t−t0)) + q̂(t): converge onto a planned request (4.9)."""

    class Params(StrictModel):
        request: Literal["R4", "R5"] = Field(default="R4", description="Planned request to converge onto.")
        alpha: PositiveFloat = Field(default=3.0, description="Convergence rate α [1/s] of (4.9).")
        tolerance: PositiveFloat = Field(default=1e-3, description="Stay on the plan's last sample until the "
                                                                   "command is this close to it [rad].")
        timeout: PositiveFloat = Field(default=5.0, description="Longest wait beyond the plan's end [s].")

    def run(self, ctx: StageContext) -> StageResult:
        """Play R_i through (4.9) from the commanded state, modalities segment by segment."""
        p = ctx.params
        request = ctx.request(p.request)
        path = PlannedPath(request.segments)
        connection = ExponentialReconnection(ctx.loop.command, path(0.0).state, p.alpha)

        def reference(tau: float) -> Reference:
            planned = path(tau)
            return planned._replace(state=connection(planned.state, tau))

        play(ctx, path, reference, path.duration)
        # (4.9) converges only asymptotically: wait on the plan's end so the next request starts on it.
        waited = 0.0
        while connection.residual(path.duration + waited) > p.tolerance and waited < p.timeout:
            waited += ctx.loop.period
            ctx.loop.step(reference(path.duration + waited))
        residual = connection.residual(path.duration + waited)
        return StageResult(f"{request.name} reconnected, residual {residual:.1e} rad",
                           {"initial_offset": float(abs(connection.coefficients.a).max()), "residual": residual,
                            "extra_wait": waited})
