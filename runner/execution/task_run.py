"""`shelfbot run`: plan every job, execute each on a backend, write report.json + run.rrd, summarise.

The pure driver behind the CLI's `run` command. A signal (SIGINT, SIGTERM) during planning or
execution still writes the report — with the jobs planned so far — and the recording of whatever
ran (the interrupted job is marked); a signal while they are written waits for them.

The backend is a plugin (`runner.backend_registry`): the cell's `backend:`, or the one named. It
is connected before the first job and closed after the last, also when a signal cut the run short.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path

from runner.api.backend import Backend, RecordingBackend
from runner.backend_registry import BackendRegistry
from runner.config import LoadedTask
from runner.execution.heap_freeze import frozen_heap
from runner.execution.job_outcome import JobOutcome
from runner.execution.job_sequence import execute_jobs
from runner.execution.product_stager import ProductStager, task_backend
from runner.execution.run_recording import RunRecording
from runner.execution.run_series import SERIES_FILE
from runner.interruption import arm, deferred, run_then_finish, signal_name
from runner.live_view import LiveView
from runner.planning.cell_scene import fixture_boxes
from runner.planning.pivot_aware import registered_pivot_aware
from runner.planning.plan_request import plan_requests
from runner.planning.task_plan import TaskPlan
from runner.planning.task_planner import plan_until_interrupted
from runner.registry import SkillRegistry
from runner.robot import Robot
from runner.run_folder import RUNS, new_run_dir
from runner.strict_json import number, write_json


@dataclass
class RunResult:
    """What a run produced: the plan, one outcome per job, the files, and the clocks [s]."""

    run_dir: Path
    plan: TaskPlan | None
    outcomes: list[JobOutcome]
    report: Path
    recording: Path
    signal: str | None = None  # the signal that interrupted the run
    job_count: int = 0  # jobs of the task, planned or not
    planning_wall: float = 0.0
    execution_wall: float = 0.0
    sim_time: float = 0.0
    execution_cpu: float = 0.0  # process CPU time of the execution [s]
    backend: str = ""  # the backend plugin's name ("" for a factory given in code)
    link: dict[str, object] | None = None  # a RecordingBackend's link report

    @property
    def interrupted(self) -> bool:
        """A signal cut the run short."""
        return self.signal is not None

    @property
    def success(self) -> bool:
        """Every job planned and succeeded, nothing interrupted."""
        return (
            not self.interrupted
            and self.plan is not None
            and len(self.outcomes) == len(self.plan.jobs)
            and all(o.success for o in self.outcomes)
        )

    @property
    def real_time_factor(self) -> float:
        """Simulated time per wall second of execution [-]."""
        return self.sim_time / self.execution_wall if self.execution_wall > 0 else float("nan")


def decision_lines(details: dict) -> list[str]:
    """What a job's fallbacks, retries and continued failures decided, a line each."""
    lines = []
    for d in details.get("steps", []):
        chosen = d["chosen"] or "nothing"
        lost = "; ".join(f"{r['tried']}: {r['failure']}" for r in d["rejected"])
        lines.append(
            f"{d['step']} ({d['kind']}): {chosen}" + (f", rejected {lost}" if lost else "")
        )
    return lines


def summary(result: RunResult) -> str:
    """The run for a person: one line per job, then the clocks."""
    done = sum(o.success for o in result.outcomes)
    total = max(result.job_count, len(result.outcomes))
    lines = [f"{done}/{total} jobs succeeded" + (" (INTERRUPTED)" if result.interrupted else "")]
    for o in result.outcomes:
        lines += [f"  {o.line()}", *(f"    {d}" for d in decision_lines(o.details))]
    executed = (
        f"execution {result.sim_time:.1f} s simulated in {result.execution_wall:.1f} s wall "
        f"({result.real_time_factor:.1f}x real time)"
        if result.sim_time > 0
        else "nothing executed"
    )
    lines.append(f"planning {result.planning_wall:.1f} s wall; {executed}")
    return "\n".join(lines)


@dataclass
class _Run:
    """One run in progress: what it plans and executes with, and where it records."""

    loaded: LoadedTask
    result: RunResult
    recording: RunRecording
    registry: SkillRegistry
    progress: Callable[[str], None]
    started: datetime

    def work(
        self,
        workers: int | None,
        backend_factory: Callable[[LoadedTask], Backend],
        stager: Callable,
    ) -> str | None:
        """Plan, then execute unless interrupted; the signal that stopped either, if any."""
        arm()  # the run folder and its recording exist: a held signal may stop the run now
        if not self.result.interrupted:
            self.plan(workers)
        if not self.result.interrupted:
            self.execute(backend_factory, stager)
        return self.result.signal

    def finish(self, signal: str | None) -> None:
        """Close the recording and write the report (with signals held back by the caller)."""
        self.result.signal = self.result.signal or signal  # the first one stopped the run
        self.recording.close()
        _write_report(self.result, self.loaded, self.started)

    def plan(self, workers: int | None) -> None:
        """Plan every job unless a plan was given; interrupted, keep the jobs planned so far."""
        wall = time.perf_counter()
        if self.result.plan is None:
            self.progress(f"planning {len(self.loaded.task.jobs)} job(s) …")
            task, products, cell = self.loaded.task, self.loaded.products, self.loaded.cell
            self.result.plan, interruption = plan_until_interrupted(
                task,
                products,
                cell,
                workers=workers,
                progress=self.progress,
                pivot_aware=registered_pivot_aware(self.registry),
                requests=plan_requests(self.loaded.pipeline.requests),
            )
            self.result.signal = signal_name(interruption) if interruption else None
        self.result.planning_wall = time.perf_counter() - wall

    def execute(self, backend_factory: Callable[[LoadedTask], Backend], stager: Callable) -> None:
        """Execute the plan on a fresh backend, connected first and closed at the end, timing it."""
        backend = backend_factory(self.loaded)
        if isinstance(backend, RecordingBackend):  # a ros2 cell's bag, beside report.json
            backend.record_into(self.result.run_dir)
        backend.connect()
        try:
            self._timed(backend, stager)
        finally:
            backend.close()
            if isinstance(backend, RecordingBackend):
                self.result.link = backend.link_report()

    def _timed(self, backend: Backend, stager: Callable) -> None:
        result = self.result
        t_sim, wall, cpu = backend.time(), time.perf_counter(), time.process_time()
        try:
            with frozen_heap():
                result.signal = execute_jobs(
                    self.loaded,
                    result.plan,
                    backend,
                    self.recording,
                    self.registry,
                    self.progress,
                    result.outcomes,
                    stager,
                )
        finally:
            result.execution_wall = time.perf_counter() - wall
            result.sim_time = backend.time() - t_sim
            result.execution_cpu = time.process_time() - cpu


def backend_of(
    loaded: LoadedTask, name: str | None = None, backends: BackendRegistry | None = None
) -> Callable[[LoadedTask], Backend]:
    """The factory of the backend plugin `name` (default: the cell's `backend:`) for this task.

    UnknownBackendError lists the registered names.
    """
    info = (backends or BackendRegistry.default()).get(name or loaded.cell.backend)
    return task_backend(info.create)


def run_task(
    loaded: LoadedTask,
    backend_factory: Callable[[LoadedTask], Backend] | None = None,
    *,
    workers: int | None = None,
    runs: Path | None = None,
    registry: SkillRegistry | None = None,
    plan: TaskPlan | None = None,
    progress: Callable[[str], None] = lambda _: None,
    stager: Callable | None = None,
    backend: str | None = None,
    live: LiveView | None = None,
) -> RunResult:
    """Plan (unless `plan` is given) and execute the task; writes <runs>/<timestamp>/.

    The run folder gets report.json and run.rrd; runs: the output folder (default
    <project root>/runs). backend_factory(loaded) builds the (unconnected) backend; default: the
    plugin `backend` names, else the cell's `backend:` (backend_of). stager(backend, job) puts a
    job's product into a simulated scene (default: ProductStager at the rough pick pose; a backend
    without a scene is left alone). live: a viewer the recording streams to as well.
    """
    started = datetime.now(UTC)
    registry = registry or SkillRegistry.default()
    backend_factory_given = backend_factory
    backend_factory = backend_factory or backend_of(loaded, backend)
    robot = Robot.from_cell(loaded.cell)  # first: a model that fails leaves no run folder
    with deferred() as opening:  # the folder and its open recording exist together or not at all
        run_dir = new_run_dir(runs or loaded.root / RUNS, started)
        recording = RunRecording(
            run_dir / "run.rrd", robot, fixture_boxes(loaded.cell), live.sinks() if live else ()
        )
    result = RunResult(
        run_dir,
        plan,
        [],
        run_dir / "report.json",
        run_dir / "run.rrd",
        opening.signal,
        job_count=len(loaded.task.jobs),
    )
    if backend_factory_given is None:
        result.backend = backend or loaded.cell.backend
    run = _Run(loaded, result, recording, registry, progress, started)
    stager = stager or ProductStager(loaded)
    late = run_then_finish(lambda: run.work(workers, backend_factory, stager), run.finish)
    result.signal = result.signal or late
    return result


def _write_report(result: RunResult, loaded: LoadedTask, started: datetime) -> None:
    write_json(
        result.report,
        {
            "kind": "run",
            "task": str(loaded.path),
            "started": started.isoformat(),
            "success": result.success,
            "interrupted": result.interrupted,
            "signal": result.signal,
            "recording": result.recording.name,
            "backend": {"name": result.backend, "link": result.link},
            "series": SERIES_FILE,
            "clocks": {
                "planning_wall": result.planning_wall,
                "execution_wall": result.execution_wall,
                "execution_cpu": result.execution_cpu,
                "sim_time": result.sim_time,
                "real_time_factor": number(result.real_time_factor, "nothing executed"),
            },
            "jobs": [o.to_dict() for o in result.outcomes],
            "plan": result.plan.to_dict() if result.plan else None,
        },
    )
