"""Campaign throughput: jobs finished per minute of wall time per worker process.

Runs `shelfbot campaign` as the CLI does (seeded variations of the task, each trial planned and
executed on the simulator in its own worker process, campaign.json and every trial's run folder
written into a temporary folder) several times and reports medians: jobs per minute per worker,
wall time per trial, and the success rate each run measured (for context; the success rate is
the campaign's measurement, not this benchmark's). Other load on the machine lowers the figure.

    python bench/bench_campaign.py [--runs 3] [--trials 2] [--workers 2] [--task tasks/refill.yaml]
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
from pathlib import Path

from runner import strict_json
from runner.campaign.campaign import CampaignSettings, run_campaign
from runner.campaign.campaign_report import all_jobs, tally, throughput
from runner.campaign.spread import PlanarSpread, Spread
from runner.config import ConfigLoader
from runner.config.issue_report import display_path
from runner.registry import SkillRegistry

ROOT = Path(__file__).resolve().parent.parent
# the issue's spread: ±1 cm, ±5°, ±15 %
STORE = Spread(pose=PlanarSpread.from_degrees(0.01, 5), mu=0.15)


def once(task: Path, trials: int, workers: int, seed: int) -> dict:
    """One campaign: its throughput [jobs/min/worker], wall per trial [s], success rate [-]."""
    loaded = ConfigLoader(SkillRegistry.default()).load_task(task)
    with tempfile.TemporaryDirectory() as out:
        result = run_campaign(loaded, CampaignSettings(trials, seed, STORE, workers), Path(out))
    return {
        "jobs_per_minute_per_worker": throughput(result),
        "jobs": len(all_jobs(result.trials)),
        "wall": result.wall,
        "trial_wall": statistics.median(t.wall for t in result.trials),
        "success_rate": tally(all_jobs(result.trials)).rate,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--trials", type=int, default=2)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--task", type=Path, default=ROOT / "tasks" / "refill.yaml")
    args = parser.parse_args()
    runs = [once(args.task, args.trials, args.workers, seed) for seed in range(args.runs)]
    keys = ("jobs_per_minute_per_worker", "trial_wall")
    median = {k: statistics.median(r[k] for r in runs) for k in keys}
    print(
        f"{args.task.name}: medians of {len(runs)} campaign(s) of {args.trials} trial(s) on "
        f"{args.workers} worker(s)\n"
        f"  throughput         {median['jobs_per_minute_per_worker']:7.2f} jobs / min / worker\n"
        f"  wall per trial     {median['trial_wall']:7.1f} s\n"
        f"reproduce: python bench/bench_campaign.py --runs {args.runs} --trials {args.trials} "
        f"--workers {args.workers} --task {display_path(args.task)}"
    )
    report = {"median_" + k: v for k, v in median.items()} | {"runs": runs}
    print(strict_json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
