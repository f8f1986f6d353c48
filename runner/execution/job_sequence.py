"""The jobs of a run in order on one backend: each job's obstacles, its execution, homing after it,
and its plan and execution recorded with signals held back.
"""

from __future__ import annotations

from collections.abc import Callable

from runner.api.backend import Backend
from runner.config import LoadedTask
from runner.exceptions import ShelfbotError
from runner.execution.execution_trace import ExecutionTrace
from runner.execution.job_executor import JobExecutor
from runner.execution.job_outcome import INTERRUPTED, JobOutcome
from runner.execution.run_recording import RunRecording, product_poses
from runner.interruption import deferred, signal_name
from runner.planning.cell_scene import fixture_boxes, placed_box, stock_boxes
from runner.planning.task_plan import TaskPlan
from runner.registry import SkillRegistry


def job_obstacles(loaded: LoadedTask, plan: TaskPlan) -> list[list]:
    """Per job, the planner's obstacles: fixtures, stock, products placed by earlier planned jobs."""
    cell = loaded.cell
    obstacles = fixture_boxes(cell) + stock_boxes(cell, loaded.task.stock, loaded.products)
    out = []
    for job, job_plan in zip(loaded.task.jobs, plan.jobs):
        out.append(list(obstacles))
        if job_plan.feasible:
            obstacles.append(placed_box(cell, job, loaded.products[job.product]))
    return out


def execute_jobs(
    loaded: LoadedTask,
    plan: TaskPlan,
    backend: Backend,
    recording: RunRecording,
    registry: SkillRegistry,
    progress: Callable[[str], None],
    outcomes: list[JobOutcome],
    stager: Callable,
) -> str | None:
    """Run every job in order, appending outcomes; returns the interrupting signal, if any."""
    robot = recording.robot
    executor = JobExecutor(backend, robot, loaded, registry, progress, stager)
    for job_plan, obstacles in zip(plan.jobs, job_obstacles(loaded, plan)):
        product = loaded.products[job_plan.product]
        held = recorded(recording.log_plan, job_plan, backend.time(), product)
        if held is not None:
            return held
        outcome, trace = executor.run(job_plan, obstacles)
        outcomes.append(outcome)
        progress(outcome.line())
        opening = loaded.cell.gripper.max_width / 2
        trace.objects.extend(product_poses(backend, backend.time()))
        if outcome.status == INTERRUPTED:
            recorded(recording.log_execution, job_plan.job, trace, opening, trace.objects)
            return outcome.details.get("signal", "SIGINT")
        signal = _home(executor, outcome, job_plan.job, opening, obstacles, trace)
        held = recorded(recording.log_execution, job_plan.job, trace, opening, trace.objects)
        if signal or held:
            return signal or held
    return None


def recorded(log: Callable[..., None], *args: object) -> str | None:
    """log(*args) with signals held back; the signal that arrived meanwhile, if any.

    A signal raised inside a Python call that rerun's native code makes panics the process
    (exit -6) instead of interrupting it, so the recording is never cut by one.
    """
    with deferred() as held:
        log(*args)
    return held.signal


def _home(
    executor: JobExecutor,
    outcome: JobOutcome,
    job: str,
    opening: float,
    obstacles: list,
    trace: ExecutionTrace,
) -> str | None:
    """Home after a job; the interrupting signal, if any. A failed homing is kept on the outcome:
    the next job homes once more before its R1, else fails."""
    try:
        executor.go_home(opening, obstacles, trace)
    except KeyboardInterrupt as interruption:
        return signal_name(interruption)
    except ShelfbotError as error:
        outcome.metrics["homing_error"] = str(error)
        executor.not_home = (job, str(error))
    return None
