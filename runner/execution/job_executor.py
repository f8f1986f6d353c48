"""The stage loop of section 4.3.2: one job's pipeline, stage by stage, on a backend.

Each pipeline stage names a registered stage skill (runner.api.skill.StageSkill), built once
per run with its validated `Params`; its `run(ctx) -> StageResult` is called with the job's
StageContext (ctx.params holds the stage's parameters). A skill that declares `snapshots` gets
a camera image into the recording before and after its stage. A JobFailure raised anywhere ends
the job with that named failure; Ctrl-C ends it as interrupted. A job that fails or is
interrupted halts the backend (`Backend.stop()`) before its outcome is written; a job that
fails while the product is held first sets it back down (runner.execution.set_down), unless the
step that failed says `on_failure: abort_job`. Fallbacks, retries and continued failures are run
by runner.execution.pipeline_steps; what they decided goes into the outcome's `steps`.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping

import numpy as np

from runner.api.backend import Backend
from runner.api.exceptions import BackendError, StageResultError
from runner.api.ground_truth import ground_truth_of
from runner.api.skill import StageResult, StageSkill
from runner.config import LoadedTask
from runner.config.pipeline import Stage
from runner.exceptions import ShelfbotError
from runner.execution.after_servo import continue_after_servo
from runner.execution.control_loop import ControlLoop
from runner.execution.exceptions import (
    HaltedHoldingFailure,
    HomingError,
    IKFailedFailure,
    JobFailure,
    JointLimitOnLiftFailure,
    NoPlanFailure,
    NotExecutableError,
    NotHomeFailure,
)
from runner.execution.execution_trace import ExecutionTrace, StageSpan
from runner.execution.homing import home_segment
from runner.execution.job_metrics import job_metrics
from runner.execution.job_outcome import FAILED, INTERRUPTED, SUCCESS, JobOutcome
from runner.execution.joint_reference import PlannedPath
from runner.execution.pipeline_steps import StepLog, StepRunner
from runner.execution.placement_record import record_truth
from runner.execution.run_recording import product_poses
from runner.execution.sensor_recording import half_resolution
from runner.execution.set_down import HELD_AND_STOPPED, final_product_pose, recover
from runner.execution.stage_context import JobStageContext, checked
from runner.execution.timed_cartesian_move import InterpolationError
from runner.interruption import signal_name
from runner.planning.cell_scene import (
    T_base_world,
    approach_opening,
    held_object,
    resting_box,
)
from runner.planning.motion_planner import PlannerSettings
from runner.planning.task_plan import JobPlan
from runner.registry import SkillInfo, SkillRegistry
from runner.robot import Robot
from runner.world import World

OPEN_SPEED = 0.1  # fingers open between jobs [m/s]
SETTLED = 1e-3  # the arm is at its set-point within this [rad]
SETTLE_TIMEOUT = 3.0  # [s]


def ik_failure(error: InterpolationError, stage: Stage, time: float) -> IKFailedFailure:
    """The named failure of an interpolated move's lost IK: joint_limit_on_lift when the lift
    stalled with a joint at its limit, else ik_failed."""
    data = {"fraction": error.fraction, "target": error.target, "stage": stage.name}
    if error.joint is not None and stage.params.get("target") == "lift":
        return JointLimitOnLiftFailure(
            str(error), time, **data, joint=error.joint, margin=error.margin
        )
    return IKFailedFailure(str(error), time, **data)


class JobExecutor:
    """Runs the pipeline of a task for each of its planned jobs on one backend."""

    def __init__(
        self,
        backend: Backend,
        robot: Robot,
        loaded: LoadedTask,
        registry: SkillRegistry,
        progress: Callable[[str], None] = lambda _: None,
        stage_product: Callable[[Backend, object], None] = lambda backend, job: None,
    ) -> None:
        self.backend, self.robot, self.loaded, self.registry = backend, robot, loaded, registry
        self.stage_product = stage_product  # puts the job's product into a simulated scene
        self.progress = progress
        self.period = 1.0 / loaded.cell.tactile.rate
        self.skills = {s.name: self._skill(s) for _, s in loaded.pipeline.located_stages()}
        self.held_stop = ""  # the job that held its product and stopped: nothing more runs or opens
        self.not_home: tuple[str, str] | None = None  # (job, error) of a failed return home

    def _skill(self, stage: Stage) -> tuple[StageSkill, SkillInfo]:
        """(skill built with its validated params, its registration) of a stage; NotExecutableError
        unless the skill plays the stage role."""
        info = self.registry.get(stage.skill)
        if info.role != "stage":
            raise NotExecutableError(stage.skill, self.registry.names("stage"))
        return info.create(info.params_model(**stage.params)), info

    def context(self, plan: JobPlan, obstacles: list, trace: ExecutionTrace) -> JobStageContext:
        """The StageContext of a planned job (its collision worlds built like the planner's)."""
        loaded, robot = self.loaded, self.robot
        job = next(j for j in loaded.task.jobs if j.name == plan.job)
        product = loaded.products[plan.product]
        grasp = product.grasp(plan.chosen_grasp)
        held = held_object(product, grasp)
        T_base_object = T_base_world(loaded.cell) @ job.pick.matrix()
        opening = approach_opening(product, grasp, loaded.cell)
        resting = resting_box(product, T_base_object)
        worlds = {
            "free": World(robot, [*obstacles, resting]),
            "holding": World(robot, obstacles, checked(held)),
            "placed": World(robot, obstacles),
        }
        loop = ControlLoop(self.backend, robot, self.period, trace)
        loop.watch = lambda t: trace.objects.extend(product_poses(self.backend, t))
        return JobStageContext(
            self.backend,
            robot,
            loaded.cell,
            loaded.task,
            job,
            product,
            grasp,
            plan.chosen,
            loop,
            trace,
            held,
            worlds,
            T_base_object,
            opening,
            list(obstacles),
        )

    def run(self, plan: JobPlan, obstacles: list) -> tuple[JobOutcome, ExecutionTrace]:
        """Execute one planned job; never raises for a job failure (it is the outcome)."""
        trace = ExecutionTrace()
        started, t0 = time.perf_counter(), self.backend.time()
        outcome = JobOutcome(plan.job, plan.product, plan.chosen_grasp, SUCCESS)
        ctx, log = None, StepLog()
        try:
            if self.held_stop:
                raise HaltedHoldingFailure(
                    f"job {self.held_stop!r} stopped with its product held: nothing more runs",
                    job=self.held_stop,
                )
            if self.not_home is not None:
                self._home_again(obstacles, trace)
            if not plan.feasible:
                raise NoPlanFailure(
                    "no grasp planned through: "
                    + "; ".join(f"{a.grasp}: {a.failed_request} {a.reason}" for a in plan.attempts)
                )
            ctx = self.context(plan, obstacles, trace)
            self.stage_product(self.backend, ctx.job)
            self.backend.command_gripper_velocity(OPEN_SPEED)
            ctx.use_world("free", ctx.approach_opening)
            steps = StepRunner(lambda stage: self._run_stage(ctx, stage), log)
            steps.run(self.loaded.pipeline.stages)
        except JobFailure as failure:
            outcome.status, outcome.failure, outcome.message, outcome.time = (
                FAILED,
                failure.kind,
                failure.message,
                failure.time,
            )
            outcome.details = failure.data
        except KeyboardInterrupt as interruption:
            name = signal_name(interruption)
            outcome.status, outcome.message = INTERRUPTED, f"interrupted by {name}"
            outcome.details = {"signal": name}
        except (
            ShelfbotError
        ) as error:  # a skill's own named error (e.g. the servo's) keeps its kind
            kind = getattr(error, "kind", None)
            outcome.status, outcome.message = FAILED, str(error)
            outcome.failure = kind if isinstance(kind, str) else "execution_error"
            outcome.time = self.backend.time()
        if outcome.status == FAILED:
            recovery = self._set_down if log.sets_down else self._hold
            recovery(ctx, outcome)
        if log.decisions:
            outcome.details = {**outcome.details, "steps": [d.to_dict() for d in log.decisions]}
        if outcome.status != SUCCESS:
            self._halt(outcome)
        outcome.sim_time, outcome.wall_time = (
            self.backend.time() - t0,
            time.perf_counter() - started,
        )
        outcome.grasp = ctx.grasp.name if ctx else outcome.grasp  # a fallback after the servo
        outcome.stages = [vars(s).copy() for s in trace.stages]
        outcome.metrics = job_metrics(trace, ctx.metrics if ctx else {})
        outcome.inspections = list(ctx.inspections) if ctx else []
        return outcome, trace

    def _set_down(self, ctx: JobStageContext | None, outcome: JobOutcome) -> None:
        """A product held at the failure goes back down first (runner.execution.set_down)."""
        recovery = recover(ctx, outcome.failure)
        if recovery.kind == HELD_AND_STOPPED:
            self.held_stop = ctx.job.name
        pose = final_product_pose(ctx)
        drops = sum(e.kind == "drop" for e in self.backend.events())
        outcome.details = {**outcome.details, **recovery.details(), "drop_events": drops}
        if pose is not None:
            outcome.details["product_pose"] = pose

    def _hold(self, ctx: JobStageContext | None, outcome: JobOutcome) -> None:
        """`abort_job`: nothing set down; a product still held stays so and nothing more runs."""
        if ctx is not None and ctx.loop.holding:
            self.held_stop = ctx.job.name
        outcome.details = {**outcome.details, "recovery": "none", "recovery_note": "abort_job"}

    def _halt(self, outcome: JobOutcome) -> None:
        """Stop the backend after a failed or interrupted job; a refusal is kept in the outcome."""
        try:
            self.backend.stop()
        except BackendError as error:
            outcome.details = {**outcome.details, "stop_error": str(error)}

    def _run_stage(self, ctx: JobStageContext, stage: Stage) -> StageResult:
        skill, info = self.skills[stage.name]
        ctx.params, ctx.stage = skill.params, stage.name
        span = StageSpan(stage.name, stage.skill, self.backend.time())
        ctx.trace.stages.append(span)
        self.progress(f"{ctx.job.name}: {stage.name} ({stage.skill}) at t = {span.start:.1f} s")
        if info.snapshots:
            self._snapshot(ctx)
        wall = time.perf_counter()
        try:
            result = skill.run(ctx)
            span.status = "done"
        except InterpolationError as error:
            span.status = "failed"
            raise ik_failure(error, stage, self.backend.time()) from error
        except BaseException:
            span.status = "failed"
            raise
        finally:
            span.end, span.wall = self.backend.time(), time.perf_counter() - wall
            record_truth(ctx.inspections, ground_truth_of(self.backend))  # beside the verdict
        if abs(self.backend.time() - (ctx.trace.t[-1] if ctx.trace.t else -1.0)) > 1e-9:
            ctx.loop.resync()  # the stage let time pass without the loop (it should not)
        if info.snapshots:
            self._snapshot(ctx)
        return self._absorb(ctx, stage, result)

    def _snapshot(self, ctx: JobStageContext) -> None:
        """One camera image (half resolution) for the recording; the backend renders only when asked."""
        try:
            ctx.trace.images.append((self.backend.time(), half_resolution(self.backend.rgbd())))
        except BackendError:
            pass  # a backend without a camera records no images

    def _absorb(self, ctx: JobStageContext, stage: Stage, result: StageResult) -> StageResult:
        """Keep a stage's metrics and its object-pose correction (visual servoing);
        StageResultError when the skill returned something else."""
        if not isinstance(result, StageResult):
            raise StageResultError(
                f"stage {stage.name!r} ({stage.skill}) returned no StageResult",
                type(result).__name__,
            )
        T = result.T_base_object
        if T is not None:
            ctx.add_metric(
                "object_pose_correction", float(np.linalg.norm(T[:3, 3] - ctx.T_base_object[:3, 3]))
            )
            ctx.correct_object_pose(T)
            continue_after_servo(ctx, self.loaded.pipeline, self.registry)
        if result.metrics:
            ctx.metrics.setdefault("stages", {})[stage.name] = {
                k: dict(v) if isinstance(v, Mapping) else v for k, v in result.metrics.items()
            }
        return result

    def _home_again(self, obstacles: list, trace: ExecutionTrace) -> None:
        """A second return home before a job whose R1 starts there; NotHomeFailure if it fails."""
        job, first = self.not_home or ("", "")
        try:
            self.go_home(self.loaded.cell.gripper.max_width / 2, obstacles, trace)
        except ShelfbotError as error:
            raise NotHomeFailure(
                f"the arm did not return home after job {job!r} ({first}); again: {error}",
                self.backend.time(),
                job=job,
                first_error=first,
                error=str(error),
            ) from error
        self.not_home = None

    def go_home(self, ctx_opening: float, obstacles: list, trace: ExecutionTrace) -> None:
        """Open the fingers (letting go of anything still held) and return to home along a planned
        path; not after a held-and-stopped failure (the product stays held where it stopped)."""
        if self.held_stop:
            return
        self.backend.command_gripper_velocity(OPEN_SPEED)
        loop = ControlLoop(self.backend, self.robot, self.period, trace)
        segment = home_segment(
            self.robot,
            World(self.robot, obstacles),
            loop.command.q,
            np.asarray(self.loaded.cell.robot.home, float),
            ctx_opening,
            PlannerSettings.from_config(self.loaded.task.planner),
        )
        if segment is not None:
            path = PlannedPath([segment])
            loop.follow(path, path.duration)
        # The next job's command starts from the measured state: let the servo catch up first.
        gap = lambda: float(np.abs(self.backend.joint_state().position - loop.command.q).max())  # noqa: E731
        if not loop.until(lambda: gap() < SETTLED, SETTLE_TIMEOUT):
            raise HomingError(gap(), loop.command.q)
