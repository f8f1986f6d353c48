"""campaign.json (strict JSON) and the summary table of a campaign.

Totals count jobs: the success rate of all jobs of the trials done with its 95 % Wilson score
interval, failures by kind, drops (`object_dropped`), and per job of the task the same; each
trial lists its variation (seeds and drawn truths), its jobs and how to reproduce it alone.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass
from typing import TYPE_CHECKING

from runner.campaign.trial import JobResult, TrialResult
from runner.campaign.wilson import Interval, wilson_interval
from runner.config.issue_report import display_path
from runner.strict_json import Undefined, write_json

if TYPE_CHECKING:
    from runner.campaign.campaign import CampaignResult

DROP = "object_dropped"


@dataclass(frozen=True)
class Tally:
    """Jobs counted: how many, how many succeeded, failures by kind (drops among them)."""

    jobs: int
    succeeded: int
    failures: dict[str, int]

    @property
    def rate(self) -> float:
        """Success rate [-]; nan without jobs."""
        return self.succeeded / self.jobs if self.jobs else float("nan")

    @property
    def interval(self) -> Interval:
        """The 95 % Wilson score interval of the rate."""
        return wilson_interval(self.succeeded, self.jobs)

    @property
    def drops(self) -> int:
        """Jobs that dropped their product."""
        return self.failures.get(DROP, 0)

    def to_dict(self) -> dict:
        """JSON-ready."""
        rate = self.rate if self.jobs else Undefined("no job ran")
        return {
            "jobs": self.jobs,
            "succeeded": self.succeeded,
            "success_rate": rate,
            "wilson_95": list(self.interval),
            "failures": self.failures,
            "drops": self.drops,
        }


def tally(jobs: list[JobResult]) -> Tally:
    """The count of these jobs."""
    kinds = Counter(j.failure or j.status for j in jobs if not j.success)
    return Tally(len(jobs), sum(j.success for j in jobs), dict(sorted(kinds.items())))


def all_jobs(trials: list[TrialResult]) -> list[JobResult]:
    """Every job of every trial."""
    return [job for trial in trials for job in trial.jobs]


def per_job(trials: list[TrialResult]) -> dict[str, Tally]:
    """Per job name of the task, its count over the trials."""
    names = list(dict.fromkeys(j.job for j in all_jobs(trials)))
    return {name: tally([j for j in all_jobs(trials) if j.job == name]) for name in names}


def reproduce_command(result: CampaignResult, trial: int) -> str:
    """The `shelfbot run` that runs trial `trial` alone."""
    task, file = display_path(result.task), display_path(result.file)
    return f"shelfbot run {task} --variation {file}#trial-{trial}"


def throughput(result: CampaignResult) -> float:
    """Jobs finished per minute of wall time per worker [1/min]; nan before any."""
    jobs = len(all_jobs(result.trials))
    workers = result.settings.workers if result.settings.ray is None else 1
    return jobs / (result.wall / 60) / workers if jobs and result.wall > 0 else float("nan")


def trial_dict(result: CampaignResult, trial: TrialResult) -> dict:
    """One trial, JSON-ready."""
    return {
        "name": f"trial-{trial.trial}",
        "trial": trial.trial,
        "wall": trial.wall,
        "run_dir": str(trial.run_dir) if trial.run_dir else None,
        "success": all(j.success for j in trial.jobs),
        "jobs": [j._asdict() for j in trial.jobs],
        "variation": trial.variation.model_dump(mode="json", exclude_none=True),
        "reproduce": reproduce_command(result, trial.trial),
    }


def campaign_dict(result: CampaignResult) -> dict:
    """The whole campaign, JSON-ready; trials in index order."""
    s = result.settings
    trials = sorted(result.trials, key=lambda t: t.trial)
    return {
        "kind": "campaign",
        "task": str(result.task),
        "started": result.started.isoformat(),
        "interrupted": result.interrupted,
        "signal": result.signal,
        "settings": {
            "trials": s.trials,
            "seed": s.seed,
            "workers": s.workers,
            "ray": s.ray,
            "spread": s.spread.to_dict(),
        },
        "trials_done": len(trials),
        "wall": result.wall,
        "jobs_per_minute_per_worker": throughput(result),
        "totals": tally(all_jobs(trials)).to_dict(),
        "per_job": {name: t.to_dict() for name, t in per_job(trials).items()},
        "trials": [trial_dict(result, t) for t in trials],
    }


def write_campaign(result: CampaignResult) -> None:
    """(Re)write campaign.json."""
    write_json(result.file, campaign_dict(result))


def _rate_line(label: str, t: Tally) -> str:
    low, high = t.interval
    rate = f"{t.rate:6.1%}" if t.jobs else "     -"
    failures = ", ".join(f"{n} {kind}" for kind, n in t.failures.items()) or "-"
    return f"{label:<24} {t.succeeded:>4}/{t.jobs:<4} {rate}  [{low:5.1%}, {high:5.1%}]  {failures}"


def summary_table(result: CampaignResult) -> str:
    """The campaign for a person: totals and per job, success rate, Wilson interval, failures."""
    total = tally(all_jobs(result.trials))
    head = (
        f"{len(result.trials)}/{result.settings.trials} trials"
        + (f" (INTERRUPTED by {result.signal})" if result.interrupted else "")
        + f", {total.drops} drop(s), {result.wall:.0f} s wall"
    )
    lines = [head, f"{'':<24} {'jobs':^9} {'rate':>6}  {'95 % Wilson':<16} failures"]
    lines += [_rate_line(name, t) for name, t in per_job(result.trials).items()]
    lines.append(_rate_line("all jobs", total))
    failed = [
        t.trial
        for t in sorted(result.trials, key=lambda t: t.trial)
        if not all(j.success for j in t.jobs)
    ]
    if failed:
        lines.append(f"reproduce a failed trial: {reproduce_command(result, failed[0])}")
    return "\n".join(lines)
