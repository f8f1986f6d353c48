"""What the executor does once the visual servo corrected the product's pose (issue 12).

The job's chain is checked from where the servo left the arm and re-planned locally where the
correction invalidated it (runner.execution.local_replan); a move onto another arm
configuration at the servoed pose is played at once, the re-planned requests replace the chosen
plan's in the stage context, and the job's `after_servo` metric says what changed. When no
continuation of the chosen grasp holds, the grasp planner's fallback (4.5) runs after the servo
too: the next grasp candidate's chain is planned from the arm's configuration with the product at
its corrected pose, its R1 is played at once, and the job goes on with that grasp.
"""

from __future__ import annotations

from collections.abc import Sequence

from runner.config.pipeline import PipelineConfig, Stage
from runner.execution.corrected_moves import CorrectedJob, Speeds
from runner.execution.joint_reference import PlannedPath
from runner.execution.local_replan import Continuation, continuation, plan_request
from runner.execution.stage_context import JobStageContext
from runner.planning.cell_scene import approach_opening, held_object
from runner.planning.motion_planner import PlannerSettings
from runner.planning.pivot_aware import registered_pivot_aware
from runner.planning.plan_request import plan_requests
from runner.planning.segment import Segment
from runner.planning.task_planner import grasp_problems, replanned_grasps
from runner.registry import SkillRegistry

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


# The re-plan predicts the approach, the lift and the reconnection of the chain of 4.5.
PREDICTED = {"R2": "grasp", "R3": "lift", "R4": "preplace"}


def predictable(ctx: JobStageContext) -> bool:
    """The chosen chain has the requests the re-plan predicts (R2 to the grasp, R3 to the lift,
    R4 to the pre-place); a pipeline that declares another chain is executed as planned."""
    goals = {r.name: r.goal for r in ctx.plan.requests}
    return all(goals.get(name) == goal for name, goal in PREDICTED.items())


def continue_after_servo(
    ctx: JobStageContext, pipeline: PipelineConfig, registry: SkillRegistry
) -> Continuation | None:
    """Check and re-plan the chain from the servoed configuration; play a repose move at once;
    fall back to the next grasp when the chosen one has no continuation that holds. None (and
    the metric says so) when the chain is not the one the re-plan predicts."""
    if not predictable(ctx):
        ctx.add_metric("after_servo", {"holds": None, "skipped": "no R2 grasp, R3 lift, R4"})
        return None
    stages = pipeline.flat_stages
    result = continuation(corrected_job(ctx, stages), ctx.plan, ctx.command.q.copy())
    if not result.holds:
        result = fallback(ctx, pipeline, registry) or result
    ctx.add_metric("after_servo", {**result.summary(), "grasp": ctx.grasp.name})
    if result.changed:
        ctx.plan = result.plan
    if result.repose is not None:
        play_segments(ctx, (result.repose,))
    return result


def play_segments(ctx: JobStageContext, segments: Sequence[Segment]) -> None:
    """Play planned segments from the command, their modalities and pivot checks with them."""
    path = PlannedPath(list(segments))
    ctx.play(path, path, path.duration)


def fallback(
    ctx: JobStageContext, pipeline: PipelineConfig, registry: SkillRegistry
) -> Continuation | None:
    """The first other grasp whose chain plans from the arm's configuration at the corrected pose:
    the context switched to it and its R1 played; None when no other grasp plans through."""
    pivot_aware = registered_pivot_aware(registry)
    requests = plan_requests(pipeline.requests)
    problems = grasp_problems(
        ctx.task, ctx.job, ctx.product, ctx.cell, ctx.obstacles, pivot_aware, requests
    )
    q = ctx.command.q.copy()
    for attempt in replanned_grasps(problems, q, ctx.T_base_object, ctx.grasp.name):
        if attempt.feasible:
            grasp = ctx.product.grasp(attempt.grasp)
            opening = approach_opening(ctx.product, grasp, ctx.cell)
            ctx.use_grasp(grasp, held_object(ctx.product, grasp), opening, attempt)
            play_segments(ctx, plan_request(attempt, "R1").segments)
            job = corrected_job(ctx, pipeline.flat_stages)
            result = continuation(job, attempt, ctx.command.q.copy())
            return result._replace(changed=("grasp", *result.changed))
    return None
