"""`shelfbot plan` / `run --dry-run`: plan every job; write report.json, a recording, a summary.

Interrupted (SIGINT, SIGTERM) while planning, the jobs planned so far are recorded and reported;
interrupted while recording, the recording is closed where it got to and the report is complete.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path

from runner.config import LoadedTask
from runner.config.pipeline import PipelineConfig
from runner.config.pipeline_outline import outline, outline_lines
from runner.interruption import deferred, run_then_finish, signal_name
from runner.live_view import LiveView
from runner.plan_recording import record
from runner.planning.cell_scene import fixture_boxes
from runner.planning.plan_request import plan_requests
from runner.planning.pose_spread import UNREACHED
from runner.planning.task_plan import GraspAttempt, JobPlan, TaskPlan
from runner.planning.task_planner import plan_until_interrupted
from runner.recording import Recording
from runner.robot import Robot
from runner.run_folder import RUNS, new_run_dir
from runner.strict_json import write_json

MODALITY_NAMES = {0: "slipping avoidance", 1: "pivoting"}


@dataclass
class DryRun:
    """What a dry run produced; `signal` names the signal that interrupted it (None: none)."""

    run_dir: Path
    plan: TaskPlan
    report: Path
    recording: Path
    signal: str | None = None

    @property
    def interrupted(self) -> bool:
        """A signal cut planning or recording short."""
        return self.signal is not None


def _request_line(request) -> str:
    parts = []
    for s in request.segments:
        pivot = f", pivot {s.pivot[0]:+.2f}→{s.pivot_end:+.2f} rad" if s.modality == 1 else ""
        parts.append(f"{MODALITY_NAMES[s.modality]} {s.duration:.1f} s{pivot}")
    what = f"{request.name} {request.motion} to {request.goal} [{request.branch}]"
    return f"    {what} {'; '.join(parts)}  (planned in {request.planning_time:.2f} s)"


def _failure_line(attempt: GraspAttempt) -> str:
    return f"    grasp {attempt.grasp!r}: {attempt.failed_request} failed ({attempt.reason}): {attempt.message}"


def spread_line(attempt: GraspAttempt) -> str:
    """The joint margin of the chosen grasp over the pose spread, as a person reads it."""
    spread = attempt.spread
    if spread is None:
        return "    pose spread: not checked"
    if spread.margin <= UNREACHED:
        return f"    pose spread: NOT REACHED at a corner ({spread.joint} fails)"
    line = f"    pose spread: joint margin {spread.margin:.3f} rad ({spread.joint})"
    if not spread.holds:  # kept only because no grasp held it: the run may meet the limit
        line += f", BELOW the required {spread.required:.3f} rad"
    return line


def spread_report(plan: TaskPlan) -> list[dict]:
    """Per job: the chosen grasp's smallest joint-limit margin over the pose spread [rad], the joint."""
    return [{"job": job.job, "grasp": job.chosen_grasp, **_spread_entry(job)} for job in plan.jobs]


def _spread_entry(job: JobPlan) -> dict:
    """The margin of one job, or null and why."""
    if not job.feasible:
        return {"margin": None, "margin_reason": "no plan"}
    if job.chosen.spread is None:
        return {"margin": None, "margin_reason": "not checked"}
    return job.chosen.spread.to_dict()


def job_summary(job: JobPlan) -> list[str]:
    """Readable lines for one job: chosen grasp, requests, or why every grasp failed."""
    head = f"{job.job} ({job.product}): "
    if not job.feasible:
        return [
            head + f"NO PLAN after {job.planning_time:.2f} s",
            *(_failure_line(a) for a in job.attempts),
        ]
    lines = [head + f"grasp {job.chosen_grasp!r}, planned in {job.planning_time:.2f} s"]
    lines += [_failure_line(a) for a in job.attempts if not a.feasible]
    return lines + [_request_line(r) for r in job.chosen.requests] + [spread_line(job.chosen)]


def summary(plan: TaskPlan, pipeline: PipelineConfig | None = None) -> str:
    """The whole plan for a person; with the pipeline, its steps first."""
    lines = outline_lines(pipeline) if pipeline is not None else []
    lines += [
        f"task {plan.task}: {sum(j.feasible for j in plan.jobs)}/{len(plan.jobs)} jobs planned "
        f"in {plan.planning_time:.2f} s"
    ]
    for job in plan.jobs:
        lines += job_summary(job)
    return "\n".join(lines)


def dry_run(
    loaded: LoadedTask,
    *,
    workers: int | None = None,
    runs: Path | None = None,
    progress: Callable[[str], None] = lambda _: None,
    live: LiveView | None = None,
) -> DryRun:
    """Plan the task and write `<runs>/<timestamp>/{report.json, plan.rrd}` (runs: <root>/runs);
    live: a viewer the recording streams to as well."""
    sinks = live.sinks() if live else ()
    started = datetime.now(UTC)
    robot = Robot.from_cell(loaded.cell)  # first: a model that fails leaves no run folder
    plan, interruption = plan_until_interrupted(
        loaded.task,
        loaded.products,
        loaded.cell,
        workers=workers,
        progress=progress,
        requests=plan_requests(loaded.pipeline.requests),
    )
    with deferred() as opening:  # the folder and its open recording exist together or not at all
        run_dir = new_run_dir(runs or loaded.root / RUNS, started)
        rec = Recording(
            run_dir / "plan.rrd", robot, fixture_boxes(loaded.cell), executed=False, sinks=sinks
        )
    result = DryRun(
        run_dir,
        plan,
        run_dir / "report.json",
        rec.path,
        signal_name(interruption) if interruption else opening.signal,
    )

    def work() -> str | None:
        progress(f"writing {rec.path.name} …")
        # Held back while recording: a signal raised inside a Python call that rerun's native
        # code makes (its numpy import) panics the process (exit -6) instead of interrupting it.
        with deferred() as held:
            record(rec, loaded, plan)
        return result.signal or held.signal

    def finish(signal: str | None) -> None:
        result.signal = result.signal or signal  # the first signal is the one that stopped the run
        rec.close()
        _write_report(result, loaded, started)

    late = run_then_finish(work, finish)
    result.signal = result.signal or late
    return result


def _write_report(result: DryRun, loaded: LoadedTask, started: datetime) -> None:
    write_json(
        result.report,
        {
            "kind": "dry_run",
            "task": str(loaded.path),
            "started": started.isoformat(),
            "feasible": result.plan.feasible and len(result.plan.jobs) == len(loaded.task.jobs),
            "interrupted": result.interrupted,
            "signal": result.signal,
            "jobs_planned": len(result.plan.jobs),
            "jobs": len(loaded.task.jobs),
            "recording": result.recording.name,
            "pipeline": outline(loaded.pipeline),
            "pose_spread": spread_report(result.plan),
            "plan": result.plan.to_dict(),
        },
    )
