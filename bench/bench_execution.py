"""The shipped task's execution alone, from one plan, with a fingerprint of what it did.

Plans `tasks/refill.yaml` once (or loads the plan pickled by an earlier call with --plan), then
executes it --runs times on the embedded simulator and prints per run the simulated time, the
execution's wall and CPU time, both real-time factors, and a SHA-256 of the run's series.npz
(every sampled signal of every job) and of report.json without its clocks. Two checkouts that
print the same fingerprint executed the task bit-identically; their clocks are comparable when
the runs alternate between them on the same machine (a shared machine's load moves both):

    PYTHONPATH=<checkout> python bench/bench_execution.py --plan /tmp/refill.plan [--runs 3]
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import pickle
import statistics
import tempfile
from pathlib import Path

import numpy as np

from runner.config import ConfigLoader
from runner.execution.task_run import run_task
from runner.planning.pivot_aware import registered_pivot_aware
from runner.planning.plan_request import plan_requests
from runner.planning.task_planner import plan_until_interrupted
from runner.registry import SkillRegistry

ROOT = Path(__file__).resolve().parent.parent
CLOCKS = ("wall", "planning_time", "started", "finished")  # report keys that hold clocks


def the_plan(loaded, registry: SkillRegistry, cache: Path | None):
    """The task's plan: loaded from `cache` when it exists, else planned (and stored there)."""
    if cache is not None and cache.exists():
        return pickle.loads(cache.read_bytes())
    plan, _ = plan_until_interrupted(
        loaded.task,
        loaded.products,
        loaded.cell,
        pivot_aware=registered_pivot_aware(registry),
        requests=plan_requests(loaded.pipeline.requests),
    )
    if cache is not None:
        cache.write_bytes(pickle.dumps(plan))
    return plan


def without_clocks(x):
    """A report's JSON without the keys that hold wall-clock times."""
    if isinstance(x, dict):
        return {k: without_clocks(v) for k, v in x.items() if not any(c in k for c in CLOCKS)}
    if isinstance(x, list):
        return [without_clocks(v) for v in x]
    return x


def fingerprint(run_dir: Path) -> tuple[str, str]:
    """SHA-256 (hex, 12 digits) of every array of series.npz, and of the jobs of report.json."""
    series = hashlib.sha256()
    with np.load(run_dir / "series.npz") as z:
        for key in sorted(z.files):
            series.update(key.encode())
            series.update(np.ascontiguousarray(z[key]).tobytes())
    jobs = without_clocks(json.loads((run_dir / "report.json").read_text()).get("jobs"))
    report = hashlib.sha256(json.dumps(jobs, sort_keys=True).encode())
    return series.hexdigest()[:12], report.hexdigest()[:12]


def once(loaded, registry: SkillRegistry, plan) -> dict:
    """One execution of `plan`: clocks [s], factors and the fingerprint."""
    with tempfile.TemporaryDirectory() as runs:
        result = run_task(loaded, runs=Path(runs), registry=registry, plan=plan)
        series, report = fingerprint(result.run_dir)
    return {
        "status": [o.status for o in result.outcomes],
        "sim": result.sim_time,
        "wall": result.execution_wall,
        "cpu": result.execution_cpu,
        "real_time_factor": result.sim_time / result.execution_wall,
        "cpu_time_factor": result.sim_time / result.execution_cpu,
        "series": series,
        "report": report,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--task", type=Path, default=ROOT / "tasks" / "refill.yaml")
    parser.add_argument("--plan", type=Path, help="pickled plan: loaded if there, else written")
    args = parser.parse_args()
    registry = SkillRegistry.default()
    loaded = ConfigLoader(registry).load_task(args.task)
    plan = the_plan(loaded, registry, args.plan)
    runs = []
    for _ in range(args.runs):
        runs.append(once(loaded, registry, plan))
        r = runs[-1]
        print(
            f"{r['status']} simulated {r['sim']:.3f} s, wall {r['wall']:.2f} s, CPU {r['cpu']:.2f} s:"
            f" {r['real_time_factor']:.2f}x real time, {r['cpu_time_factor']:.2f}x CPU time;"
            f" series {r['series']} report {r['report']} (load {os.getloadavg()[0]:.1f})"
        )
    for key in ("real_time_factor", "cpu_time_factor"):
        print(f"median {key}: {statistics.median(r[key] for r in runs):.2f}")


if __name__ == "__main__":
    main()
