"""A campaign: N seeded trials of a task in parallel, collected as they finish.

Worker processes on this machine by default (`concurrent.futures`), a Ray cluster when given
an address (`ray_pool`). campaign.json is rewritten after every finished trial, so a campaign
cut short — a signal (SIGINT, SIGTERM), a lost worker — keeps every trial done; a signal
stops the workers at once and abandons the trials still running.
"""

from __future__ import annotations

import multiprocessing
import os
import time
from collections.abc import Callable, Iterator
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path

from runner.campaign.campaign_report import write_campaign
from runner.campaign.exceptions import TrialLostError
from runner.campaign.spread import PlanarSpread, Spread
from runner.campaign.trial import TrialResult, run_trial
from runner.campaign.variation import Variation, draw
from runner.config import LoadedTask
from runner.interruption import arm, run_then_finish, worker_init

CAMPAIGN_FILE = "campaign.json"


@dataclass(frozen=True)
class CampaignSettings:
    """`trials` seeded `seed` within `spread`, on `workers` processes or at Ray address `ray`."""

    trials: int
    seed: int
    spread: Spread
    workers: int = 1
    ray: str | None = None


@dataclass
class CampaignResult:
    """The trials done (in the order they finished), and the signal that cut the campaign short."""

    task: Path
    settings: CampaignSettings
    out: Path
    started: datetime
    trials: list[TrialResult] = field(default_factory=list)
    signal: str | None = None
    wall: float = 0.0  # [s]

    @property
    def file(self) -> Path:
        """campaign.json."""
        return self.out / CAMPAIGN_FILE

    @property
    def interrupted(self) -> bool:
        """A signal cut the campaign short."""
        return self.signal is not None


def settings_from_options(
    trials: int,
    seed: int,
    pose: tuple[float, float] | None,
    pick: tuple[float, float] | None,
    mu: float | None,
    workers: int | None,
    ray: str | None,
) -> CampaignSettings:
    """From the command line's options (spreads in metres and degrees); raises CampaignError.

    workers: default one per CPU, at most one per trial; a Ray address needs ray installed.
    """
    from runner.campaign.ray_pool import require_ray

    if ray is not None:
        require_ray(ray)
    planar = lambda p, name: None if p is None else PlanarSpread.from_degrees(*p, name)  # noqa: E731
    spread = Spread(pose=planar(pose, "--pose-error"), pick=planar(pick, "--pick-error"), mu=mu)
    workers = workers or max(1, min(trials, os.cpu_count() or 1))
    return CampaignSettings(trials, seed, spread, workers, ray)


def default_folder(runs: Path) -> Path:
    """runs/campaign-<UTC timestamp>."""
    return runs / datetime.now(UTC).strftime("campaign-%Y%m%d-%H%M%S")


def variations(loaded: LoadedTask, settings: CampaignSettings) -> list[Variation]:
    """Every trial's variation, drawn in the parent (cheap; the trials run elsewhere)."""
    return [draw(loaded, settings.spread, settings.seed, i) for i in range(settings.trials)]


def run_campaign(
    loaded: LoadedTask,
    settings: CampaignSettings,
    out: Path,
    on_trial: Callable[[TrialResult], None] = lambda _: None,
) -> CampaignResult:
    """Run every trial; out/campaign.json holds the trials done after each one and at the end."""
    result = CampaignResult(loaded.path, settings, out, datetime.now(UTC))
    started = time.perf_counter()
    out.mkdir(parents=True, exist_ok=True)

    def collect(trial: TrialResult) -> None:
        result.trials.append(trial)
        result.wall = time.perf_counter() - started
        write_campaign(result)
        on_trial(trial)

    def work() -> None:
        arm()  # the campaign's folder exists: a signal held since start-up may stop it now
        for trial in _results(loaded, settings, out):
            collect(trial)

    def finish(signal: str | None) -> None:
        result.signal = signal
        result.wall = time.perf_counter() - started
        write_campaign(result)

    run_then_finish(work, finish)
    return result


def _results(loaded: LoadedTask, settings: CampaignSettings, out: Path) -> Iterator[TrialResult]:
    """The trials' results as they finish, from the pool the settings ask for."""
    calls = [(loaded, v, out) for v in variations(loaded, settings)]
    if settings.ray is not None:
        from runner.campaign.ray_pool import ray_results

        return ray_results(settings.ray, calls)
    return _pool_results(calls, settings.workers)


def _pool_results(calls: list[tuple], workers: int) -> Iterator[TrialResult]:
    """run_trial on each call in `workers` local processes, yielding results as they finish."""
    others = set(multiprocessing.active_children())  # children that are not the pool's workers
    pool = ProcessPoolExecutor(workers, initializer=worker_init)
    pending = {pool.submit(run_trial, *call): call[1].trial for call in calls}
    try:
        while pending:
            done, _ = wait(pending, return_when=FIRST_COMPLETED)
            for future in sorted(done, key=pending.get):
                yield _result(future, pending.pop(future))
    except BaseException:  # a signal, a lost worker, the caller stopping: no trial keeps running
        _stop(pool, others)
        raise
    pool.shutdown()


def _result(future: Future, trial: int) -> TrialResult:
    try:
        return future.result()
    except BrokenProcessPool as broken:
        raise TrialLostError(trial, str(broken) or type(broken).__name__) from None


def _stop(pool: ProcessPoolExecutor, others: set) -> None:
    """Drop the queued trials and end the running ones' workers now."""
    pool.shutdown(wait=False, cancel_futures=True)
    workers = set(multiprocessing.active_children()) - others
    for worker in workers:
        worker.terminate()
    for worker in workers:
        worker.join(timeout=5)
