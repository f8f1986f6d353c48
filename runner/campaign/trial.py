"""One trial of a campaign: the task with its variation applied, run by `run_task` in its folder.

The same inputs reproduce it alone: `shelfbot run TASK --variation DIR/campaign.json#trial-N`
applies the variation stored for trial N the same way (`varied_run`).
"""

from __future__ import annotations

import functools
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import NamedTuple

from runner.api.backend import Backend
from runner.backends.sim.plugin import simulated_cell
from runner.campaign.variation import Variation, apply
from runner.config import LoadedTask
from runner.exceptions import ShelfbotError
from runner.execution.job_outcome import FAILED, JobOutcome
from runner.execution.task_run import run_task
from runner.registry import SkillRegistry

RUN_ERROR = "run_error"  # failure kind of every job of a trial whose run raised before its jobs ran
NOT_RUN = "not_run"  # status of a job the trial's run never reached


class VariedRun(NamedTuple):
    """What `run_task` needs to run a variation: the varied task and its simulator factory."""

    loaded: LoadedTask
    backend_factory: Callable[[LoadedTask], Backend]


def varied_run(loaded: LoadedTask, variation: Variation) -> VariedRun:
    """The task with the variation's truths, on a simulator seeded with its noise seed."""
    factory = functools.partial(simulated_cell, seed=variation.noise_seed)
    return VariedRun(apply(loaded, variation), factory)


class JobResult(NamedTuple):
    """One job of a trial: status (success | failed | interrupted | not_run), failure kind."""

    job: str
    product: str
    status: str
    failure: str | None
    message: str

    @property
    def success(self) -> bool:
        """The job succeeded."""
        return self.status == "success"


@dataclass(frozen=True)
class TrialResult:
    """A finished trial: its variation, one result per job of the task, its run folder, wall [s]."""

    variation: Variation
    jobs: tuple[JobResult, ...]
    run_dir: Path | None
    wall: float

    @property
    def trial(self) -> int:
        """The trial's index."""
        return self.variation.trial


def run_trial(loaded: LoadedTask, variation: Variation, out: Path) -> TrialResult:
    """Run the variation of the task on the simulator; its run folder lands in out/trial-N/."""
    started = time.perf_counter()
    varied = varied_run(loaded, variation)
    try:
        result = run_task(
            varied.loaded,
            varied.backend_factory,
            runs=out / f"trial-{variation.trial}",
            registry=SkillRegistry.default(),
        )
    except ShelfbotError as error:
        jobs = tuple(_raised(job.name, job.product, error) for job in loaded.task.jobs)
        return TrialResult(variation, jobs, None, time.perf_counter() - started)
    jobs = _job_results(loaded, result.outcomes)
    return TrialResult(variation, jobs, result.run_dir, time.perf_counter() - started)


def _job_results(loaded: LoadedTask, outcomes: list[JobOutcome]) -> tuple[JobResult, ...]:
    """One result per job of the task, in order; a job without an outcome was not run."""
    by_name = {o.job: o for o in outcomes}
    results = []
    for job in loaded.task.jobs:
        o = by_name.get(job.name)
        results.append(
            JobResult(job.name, job.product, NOT_RUN, None, "")
            if o is None
            else JobResult(o.job, o.product, o.status, o.failure, o.message)
        )
    return tuple(results)


def _raised(job: str, product: str, error: ShelfbotError) -> JobResult:
    return JobResult(job, product, FAILED, RUN_ERROR, str(error))
