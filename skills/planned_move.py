"""Execute one planned request of the chain (4.5) as planned, segment by segment with its modalities."""

from runner.api import StageContext, StageResult, StageSkill, skill
from runner.api.failures import PlanStartError
from runner.api.motion import PlannedPath
from skills.catalog import PlannedMoveParams

# The plan is played as it is only from where it starts: farther than this, use `reconnect` [rad].
START_TOLERANCE = 0.02


@skill("planned_move")
class PlannedMove(StageSkill):
    """Follow a planned request's timed joint trajectory (R1: to the rough pre-grasp; R5: place, 4.3.2)."""

    Params = PlannedMoveParams

    def run(self, ctx: StageContext) -> StageResult:
        """Stream R_i; the modality of each segment goes to the grasp controller as it starts."""
        request = ctx.request(ctx.params.request)
        path = PlannedPath(request.segments)
        gap = float(abs(path(0.0).state.q - ctx.command.q).max())
        if gap > START_TOLERANCE:
            # Not a failure of the job but of the pipeline: the plan starts elsewhere.
            raise PlanStartError(request.name, gap)
        ctx.play(path, path, path.duration)
        return StageResult(
            f"{request.name}: {len(request.segments)} segment(s), modalities "
            f"{list(request.modalities)}",
            {"start_gap": gap},
        )
