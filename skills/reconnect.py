"""Exponential reconnection of the commanded trajectory onto the planned one, eq. (4.9)."""

from runner.api import StageContext, StageResult, StageSkill, skill
from runner.api.motion import ExponentialReconnection, PlannedPath, Reference
from skills.catalog import ReconnectParams


@skill("reconnect")
class Reconnect(StageSkill):
    """q(t) = (q_l − q̂(t)) e^(−α(t−t0)) + q̂(t): converge onto a planned request (4.9)."""

    Params = ReconnectParams

    def run(self, ctx: StageContext) -> StageResult:
        """Play R_i through (4.9) from the commanded state, modalities segment by segment."""
        p = ctx.params
        request = ctx.request(p.request)
        path = PlannedPath(request.segments)
        connection = ExponentialReconnection(ctx.command, path(0.0).state, p.alpha)

        def reference(tau: float) -> Reference:
            planned = path(tau)
            return planned._replace(state=connection(planned.state, tau))

        ctx.play(path, reference, path.duration)
        # (4.9) converges only asymptotically: wait on the plan's end so the next request starts on it.
        waited = 0.0
        while connection.residual(path.duration + waited) > p.tolerance and waited < p.timeout:
            waited += ctx.period
            ctx.step(reference(path.duration + waited))
        residual = connection.residual(path.duration + waited)
        return StageResult(
            f"{request.name} reconnected, residual {residual:.1e} rad",
            {
                "initial_offset": float(abs(connection.coefficients.a).max()),
                "residual": residual,
                "extra_wait": waited,
            },
        )
