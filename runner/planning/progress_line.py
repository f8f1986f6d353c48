"""The lines `plan` and `run` print while planning: a job starting, a job planned."""

from __future__ import annotations

from runner.config.object import ObjectConfig
from runner.config.task import Job, TaskConfig
from runner.planning.task_plan import JobPlan


def planned_line(job: JobPlan) -> str:
    """The progress line of one planned job."""
    outcome = f"grasp {job.chosen_grasp!r}" if job.feasible else "NO PLAN"
    return f"planned {job.job} in {job.planning_time:.1f} s: {outcome}"


def planning_line(task: TaskConfig, job: Job, library: dict[str, ObjectConfig]) -> str:
    """The progress line of a job whose planning starts: which of how many, and its candidates."""
    number = next(i for i, each in enumerate(task.jobs, 1) if each is job)
    grasps = len(library[job.product].grasps)
    return (
        f"planning job {number}/{len(task.jobs)} {job.name} ({job.product}, "
        f"{grasps} grasp candidate{'s' if grasps != 1 else ''}) …"
    )
