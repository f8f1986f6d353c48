"""What the executor does once the visual servo corrected the product's pose (issue 12).

The job's chain is checked from where the servo left the arm and re-planned locally where the
correction invalidated it (runner.execution.local_replan); a move onto another arm
configuration at the servoed pose is played at once, the re-planned requests replace the chosen
plan's in the stage context, and the job's `after_servo` metric says what changed.
"""

from __future__ import annotations

from collections.abc import Sequence

from runner.config.pipeline import Stage
from runner.execution.corrected_moves import CorrectedJob, Speeds
from runner.execution.joint_reference import PlannedPath
from runner.execution.local_replan import Continuation, continuation
from runner.execution.stage_context import JobStageContext
from runner.planning.motion_planner import PlannerSettings

MOVE_SKILL, RECONNECT_SKILL = "interpolated_move", "reconnect"  # the stages the re-plan predicts


def _speeds(params: dict) -> tuple[float, float]:
    """(speed [m/s], angular speed [rad/s]) of an interpolated-move stage's parameters."""
    return float(params.get("speed", 0.05)), float(params.get("angular_speed", 0.5))


def pipeline_speeds(stages: Sequence[Stage]) -> Speeds:
    """The approach's and the lift's speeds and R4's α as the pipeline's stages set them."""
    moves = {s.params.get("target"): s.params for s in stages if s.skill == MOVE_SKILL}
    alphas = [s.params.get("alpha", 3.0) for s in stages if s.skill == RECONNECT_SKILL]
    default = Speeds()
    return Speeds(
        _speeds(moves["grasp"]) if "grasp" in moves else default.approach,
        _speeds(moves["lift"]) if "lift" in moves else default.lift,
        float(alphas[0]) if alphas else default.alpha,
    )


def corrected_job(ctx: JobStageContext, stages: Sequence[Stage]) -> CorrectedJob:
    """The re-plan's view of a job in execution."""
    planner = ctx.task.planner
    return CorrectedJob(
        ctx.robot,
        ctx.worlds,
        ctx.grasp,
        ctx.approach_opening,
        ctx.held.opening,
        planner.lift_height,
        pipeline_speeds(stages),
        planner.pose_uncertainty.joint_margin,
        PlannerSettings.from_config(planner),
    )


def continue_after_servo(ctx: JobStageContext, stages: Sequence[Stage]) -> Continuation:
    """Check and re-plan the chain from the servoed configuration; play a repose move at once."""
    result = continuation(corrected_job(ctx, stages), ctx.plan, ctx.command.q.copy())
    ctx.add_metric("after_servo", result.summary())
    if result.changed:
        ctx.plan = result.plan
    if result.repose is not None:
        path = PlannedPath([result.repose])
        ctx.play(path, path, path.duration)
    return result
