"""Wall time of the whole shipped task (planning + simulated execution) and the execution's real-time factor.

Runs `tasks/refill.yaml` end to end as `shelfbot run` does (plan every job, execute each on the
embedded simulator with the grasp controller in the loop, write report and recording into a
temporary folder) several times and reports medians: total wall time, planning wall time,
execution wall time, simulated time, simulated / execution wall time (target >= 30 on an idle
machine, issue 17) and / execution CPU time (which other jobs on a shared machine disturb less), the same
for the job stage loops alone (without homing between jobs and writing the recording), per
skill simulated vs wall time, and the process CPU time of the whole run (planning runs in
this process with the task's workers: 1), which other jobs on a shared machine disturb less.
The shipped jobs put each product 0.5-1 cm / 1-2.3 deg off its rough pose (`sim_offset`), so
the visual servo has real work. The first lines
printed are the headline medians: planning wall, execution wall, simulated time, real-time
factor of the execution and of the servo stage alone.

    python bench/bench_run.py [--runs 3] [--task tasks/refill.yaml]
"""

from __future__ import annotations

import argparse
import os
import statistics
import tempfile
import time
from collections import defaultdict
from pathlib import Path

from runner import strict_json
from runner.config import ConfigLoader
from runner.execution.task_run import run_task
from runner.registry import SkillRegistry

ROOT = Path(__file__).resolve().parent.parent
TARGET = 30.0  # issue 17: the shipped task at >= 30x real time on an idle machine


def once(task: Path, registry: SkillRegistry) -> dict:
    """One full run: clocks [s] and per-skill (sim, wall) sums."""
    loaded = ConfigLoader(registry).load_task(task)
    with tempfile.TemporaryDirectory() as runs:
        started, cpu = time.perf_counter(), time.process_time()
        result = run_task(loaded, runs=Path(runs), registry=registry)
        total, cpu = time.perf_counter() - started, time.process_time() - cpu
    skills: dict[str, list[float]] = defaultdict(lambda: [0.0, 0.0])
    for outcome in result.outcomes:
        for stage in outcome.stages:
            skills[stage["skill"]][0] += stage["end"] - stage["start"]
            skills[stage["skill"]][1] += stage["wall"]
    servo_sim, servo_wall = skills.get("visual_servo", (float("nan"), float("nan")))
    jobs_wall = sum(o.wall_time for o in result.outcomes)
    jobs_sim = sum(o.sim_time for o in result.outcomes)
    return {
        "total_wall": total,
        "total_cpu": cpu,
        "planning_wall": result.planning_wall,
        "execution_wall": result.execution_wall,
        "sim_time": result.sim_time,
        "real_time_factor": result.real_time_factor,
        "execution_cpu": result.execution_cpu,
        "cpu_time_factor": result.sim_time / result.execution_cpu,
        "stage_loop_real_time_factor": jobs_sim / jobs_wall if jobs_wall else float("nan"),
        "servo_sim": servo_sim,
        "servo_wall": servo_wall,
        "servo_real_time_factor": servo_sim / servo_wall,
        "outcomes": [o.status for o in result.outcomes],
        "skills": dict(skills),
    }


def median_of(runs: list[dict], key: str) -> float:
    return statistics.median(r[key] for r in runs)


def headline(runs: list[dict], task: Path) -> str:
    """The medians the issue asks for, one per line."""
    m = {
        k: median_of(runs, k)
        for k in (
            "planning_wall",
            "execution_wall",
            "sim_time",
            "real_time_factor",
            "cpu_time_factor",
            "servo_sim",
            "servo_wall",
            "servo_real_time_factor",
        )
    }
    return (
        f"{task.name}: medians of {len(runs)} run(s)\n"
        f"  planning wall      {m['planning_wall']:7.2f} s\n"
        f"  execution wall     {m['execution_wall']:7.2f} s\n"
        f"  simulated time     {m['sim_time']:7.2f} s\n"
        f"  real-time factor   {m['real_time_factor']:7.2f} x (target {TARGET:g})\n"
        f"  CPU-time factor    {m['cpu_time_factor']:7.2f} x (simulated s per execution CPU s)\n"
        f"  servo stage        {m['servo_sim']:7.2f} s simulated in {m['servo_wall']:.2f} s wall: "
        f"{m['servo_real_time_factor']:.2f} x"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--task", type=Path, default=ROOT / "tasks" / "refill.yaml")
    args = parser.parse_args()
    task = args.task
    registry = SkillRegistry.default()
    runs = [once(task, registry) for _ in range(args.runs)]
    print(headline(runs, task))
    keys = (
        "total_wall",
        "total_cpu",
        "planning_wall",
        "execution_wall",
        "execution_cpu",
        "sim_time",
        "real_time_factor",
        "cpu_time_factor",
        "stage_loop_real_time_factor",
        "servo_sim",
        "servo_wall",
        "servo_real_time_factor",
    )
    report = {f"median_{k}": median_of(runs, k) for k in keys}
    names = sorted({name for r in runs for name in r["skills"]})
    report["median_per_skill_sim_over_wall"] = {
        n: statistics.median(
            r["skills"][n][0] / r["skills"][n][1] for r in runs if n in r["skills"]
        )
        for n in names
    }
    report["median_per_skill_sim_and_wall"] = {
        n: [
            round(statistics.median(r["skills"][n][i] for r in runs if n in r["skills"]), 3)
            for i in (0, 1)
        ]
        for n in names
    }
    report["outcomes"] = [r["outcomes"] for r in runs]
    report["runs_real_time_factor"] = [round(r["real_time_factor"], 2) for r in runs]
    report["target"] = TARGET
    report["target_met"] = report["median_real_time_factor"] >= TARGET
    report["load_average_1min"] = os.getloadavg()[0]  # other jobs on the machine slow every number
    print(strict_json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
