"""`shelfbot run`: plan every job, execute each on a backend, write report.json + run.rrd, summarise.

The pure driver behind the CLI's `run` command. A Ctrl-C during planning or execution
still writes the report and the recording of whatever ran (the interrupted job is marked).
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import time
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path
from typing import Callable

from runner.backends.base import Backend
from runner.config import LoadedTask
from runner.exceptions import ShelfbotError
from runner.execution.job_executor import JobExecutor
from runner.execution.job_outcome import INTERRUPTED, JobOutcome
from runner.execution.run_recording import RunRecording, product_poses
from runner.execution.simulated_cell import ProductStager, simulated_cell
from runner.planning.cell_scene import T_base_world, T_world_target, fixture_boxes, product_box, stock_boxes
from runner.planning.task_plan import TaskPlan
from runner.planning.task_planner import plan_task
from runner.registry import SkillRegistry
from runner.report import new_run_dir, write_json
from runner.robot import Robot


@dataclass
class RunResult:
    """What a run produced: the plan, one outcome per job, the files, and the clocks [s]."""

    run_dir: Path
    plan: TaskPlan | None
    outcomes: list[JobOutcome]
    report: Path
    recording: Path
    interrupted: bool = False
    planning_wall: float = 0.0
    execution_wall: float = 0.0
    sim_time: float = 0.0
    execution_cpu: float = 0.0  # process CPU time of the execution [s]

    @property
    def success(self) -> bool:
        """Every job planned and succeeded, nothing interrupted."""
        return (not self.interrupted and self.plan is not None and len(self.outcomes) == len(self.plan.jobs)
                and all(o.success for o in self.outcomes))

    @property
    def real_time_factor(self) -> float:
        """Simulated time per wall second of execution [-]."""
        return self.sim_time / self.execution_wall if self.execution_wall > 0 else float("nan")


def job_obstacles(loaded: LoadedTask, plan: TaskPlan) -> list[list]:
    """Per job, the planner's obstacles: fixtures, stock, products placed by earlier planned jobs."""
    cell, T = loaded.cell, T_base_world(loaded.cell)
    obstacles = fixture_boxes(cell) + stock_boxes(cell, loaded.task.stock, loaded.products)
    out = []
    for job, job_plan in zip(loaded.task.jobs, plan.jobs):
        out.append(list(obstacles))
        if job_plan.feasible:
            product = loaded.products[job.product]
            obstacles.append(product_box(f"placed/{job.name}", product, T @ T_world_target(cell, job.place, product)))
    return out


def summary(result: RunResult) -> str:
    """The run for a person: one line per job, then the clocks."""
    done = sum(o.success for o in result.outcomes)
    total = len(result.plan.jobs) if result.plan else len(result.outcomes)
    lines = [f"{done}/{total} jobs succeeded" + (" (INTERRUPTED)" if result.interrupted else "")]
    lines += [f"  {o.line()}" for o in result.outcomes]
    executed = (f"execution {result.sim_time:.1f} s simulated in {result.execution_wall:.1f} s wall "
                f"({result.real_time_factor:.1f}x real time)" if result.sim_time > 0 else "nothing executed")
    lines.append(f"planning {result.planning_wall:.1f} s wall; {executed}")
    return "\n".join(lines)


def _execute(loaded: LoadedTask, plan: TaskPlan, backend: Backend, recording: RunRecording,
             registry: SkillRegistry, progress: Callable[[str], None], outcomes: list[JobOutcome],
             stager: Callable) -> bool:
    """Run every job in order, appending outcomes; returns True when interrupted."""
    robot = recording.robot
    executor = JobExecutor(backend, robot, loaded, registry, progress, stager)
    for job_plan, obstacles in zip(plan.jobs, job_obstacles(loaded, plan)):
        recording.log_plan(job_plan.job, job_plan.chosen)
        outcome, trace = executor.run(job_plan, obstacles)
        outcomes.append(outcome)
        progress(outcome.line())
        opening = loaded.cell.gripper.max_width / 2
        trace.objects.extend(product_poses(backend, backend.time()))
        if outcome.status == INTERRUPTED:
            recording.log_execution(job_plan.job, trace, opening, trace.objects)
            return True
        try:
            executor.go_home(opening, obstacles, trace)
        except KeyboardInterrupt:
            return True
        except ShelfbotError as error:  # the next job's R1 will not start at home: it fails, named
            outcome.metrics["homing_error"] = str(error)
        finally:
            recording.log_execution(job_plan.job, trace, opening, trace.objects)
    return False


def run_task(loaded: LoadedTask, backend_factory: Callable[[LoadedTask], Backend] = simulated_cell, *,
             workers: int | None = None, runs: Path | None = None, registry: SkillRegistry | None = None,
             plan: TaskPlan | None = None, progress: Callable[[str], None] = lambda _: None,
             stager: Callable | None = None) -> RunResult:
    """Plan (unless `plan` is given) and execute the task; writes runs/<timestamp>/{report.json, run.rrd}.

    stager(backend, job) puts a job's product into a simulated scene (default: ProductStager at the
    rough pick pose); a hardware backend factory passes `lambda backend, job: None`.
    """
    started = datetime.now(timezone.utc)
    registry = registry or SkillRegistry.default()
    run_dir = new_run_dir(runs or loaded.root / "runs", started)
    robot = Robot.load(loaded.cell.robot.urdf)
    recording = RunRecording(run_dir / "run.rrd", robot, fixture_boxes(loaded.cell))
    outcomes: list[JobOutcome] = []
    result = RunResult(run_dir, plan, outcomes, run_dir / "report.json", run_dir / "run.rrd")
    wall = time.perf_counter()
    try:
        if plan is None:
            progress(f"planning {len(loaded.task.jobs)} job(s) …")
            result.plan = plan_task(loaded.task, loaded.products, loaded.cell, workers=workers)
        result.planning_wall = time.perf_counter() - wall
        backend = backend_factory(loaded)
        t_sim, wall, cpu = backend.time(), time.perf_counter(), time.process_time()
        try:
            result.interrupted = _execute(loaded, result.plan, backend, recording, registry, progress, outcomes,
                                          stager or ProductStager(loaded))
        finally:
            result.execution_wall, result.sim_time = time.perf_counter() - wall, backend.time() - t_sim
            result.execution_cpu = time.process_time() - cpu
    except KeyboardInterrupt:
        result.interrupted = True
    finally:
        recording.close()
        _write_report(result, loaded, started)
    return result


def _write_report(result: RunResult, loaded: LoadedTask, started: datetime) -> None:
    write_json(result.report, {
        "kind": "run", "task": str(loaded.path), "started": started.isoformat(), "success": result.success,
        "interrupted": result.interrupted, "recording": result.recording.name,
        "clocks": {"planning_wall": result.planning_wall, "execution_wall": result.execution_wall,
                   "execution_cpu": result.execution_cpu, "sim_time": result.sim_time,
                   "real_time_factor": result.real_time_factor},
        "jobs": [o.to_dict() for o in result.outcomes],
        "plan": result.plan.to_dict() if result.plan else None})


def open_viewer(recording: Path) -> str:
    """Start the rerun viewer on a recording when a display and the viewer exist; says what happened."""
    binary = shutil.which("rerun") or shutil.which("rerun", path=str(Path(sys.executable).parent))
    if binary is None:
        return f"no rerun viewer installed; open {recording} elsewhere"
    if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        return f"no display to open the rerun viewer on; open {recording} with `rerun {recording}` elsewhere"
    subprocess.Popen([binary, str(recording)], start_new_session=True)
    return f"rerun viewer started on {recording}"
