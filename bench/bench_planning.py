"""Planning benchmark: median planning time and success rate per request kind and per full job, over seeds.

    .venv/bin/python bench/bench_planning.py [--task tasks/refill.yaml] [--seeds 5] [--out FILE.json]

Request kinds: R1..R5 of the chain (4.5) on the shipped task (also grouped by the Algorithm 1
branch that answered: "branch:standard" is the standard request), and the three branches of
Algorithm 1 on the figure 4.11 scenes of tests/planning/scenes.py. A full job is every grasp of the product
planned through all five requests (selection 'shortest', so no grasp is skipped); its line counts
the OMPL searches that ran out of their iteration budget ("budget fails", re-seeded retries and
Algorithm 1's fallbacks included) and the runs with any. Targets (issue 17): a full job under
0.3 s median, no job failing its budget over 10 seeds.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from collections import defaultdict
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from runner import strict_json  # noqa: E402
from runner.config.loader import ConfigLoader  # noqa: E402
from runner.planning import motion_planner  # noqa: E402
from runner.planning.cell_scene import fixture_boxes, stock_boxes  # noqa: E402
from runner.planning.exceptions import NoPathError, PlanningError  # noqa: E402
from runner.planning.manipulator_planner import ManipulatorPlanner  # noqa: E402
from runner.planning.motion_planner import PlannerSettings  # noqa: E402
from runner.planning.task_planner import plan_job  # noqa: E402
from runner.registry import SkillRegistry  # noqa: E402
from skills.pivot_move import PivotingPlan  # noqa: E402
from tests.planning import scenes  # noqa: E402
from tests.shipped import shipped_robot  # noqa: E402

SCENES = {
    "alg1_standard": scenes.easy_place,
    "alg1_vertical_object_pivot": scenes.lying_to_standing,
    "alg1_gripper_pivot": scenes.narrow_shelf,
}


def summary(
    times: list[float],
    successes: int,
    runs: int,
    fails: list[int] | None = None,
    cpu: list[float] | None = None,
) -> dict:
    """Median, max and success rate; with `fails` (per run) the budget failures and failing runs,
    with `cpu` the median process time [s] (the load-independent figure on a shared machine)."""
    out = {
        "median_s": statistics.median(times) if times else None,
        "max_s": max(times) if times else None,
        "success_rate": successes / runs if runs else None,
        "runs": runs,
    }
    if fails is not None:
        out |= {"budget_failures": sum(fails), "runs_failing_budget": sum(f > 0 for f in fails)}
    if cpu:
        out["cpu_median_s"] = statistics.median(cpu)
    return out


class BudgetCount:
    """Counts the OMPL searches that end without a path (NoPathError) while installed."""

    def __init__(self) -> None:
        self.failures = 0
        self.search = motion_planner.plan_joint_path

    def __call__(self, *args, **kwargs):
        try:
            return self.search(*args, **kwargs)
        except NoPathError:
            self.failures += 1
            raise


def bench_jobs(task_path: Path, seeds: int) -> tuple[dict, dict]:
    """Per request kind R1..R5 and per job, over seeds."""
    loaded = ConfigLoader(SkillRegistry.default()).load_task(task_path)
    task, cell, library = loaded.task, loaded.cell, loaded.products
    requests: dict[str, list[tuple[float, bool]]] = defaultdict(list)
    jobs: dict[str, list[tuple[float, bool, int, float]]] = defaultdict(list)
    count = BudgetCount()
    motion_planner.plan_joint_path = count  # straight_or_planned looks it up when it calls it
    for seed in range(seeds):
        seeded = task.model_copy(
            update={
                "planner": task.planner.model_copy(update={"seed": seed, "selection": "shortest"})
            }
        )
        obstacles = fixture_boxes(cell) + stock_boxes(cell, task.stock, library)
        for job in task.jobs:
            started, cpu, failures = time.perf_counter(), time.process_time(), count.failures
            plan = plan_job(seeded, job, library[job.product], cell, list(obstacles))
            elapsed, cpu = time.perf_counter() - started, time.process_time() - cpu
            jobs[job.name].append((elapsed, plan.feasible, count.failures - failures, cpu))
            for attempt in plan.attempts:
                for r in attempt.requests:
                    requests[r.name].append((r.planning_time, True))
                    requests[f"branch:{r.branch}"].append((r.planning_time, True))
                if attempt.failed_request is not None:
                    # the failed request's time is the attempt time minus the successful requests
                    spent = attempt.planning_time - sum(r.planning_time for r in attempt.requests)
                    requests[attempt.failed_request].append((spent, False))
    motion_planner.plan_joint_path = count.search
    jobs["all jobs"] = [x for v in list(jobs.values()) for x in v]
    return (
        {
            k: summary([t for t, _ in v], sum(ok for _, ok in v), len(v))
            for k, v in sorted(requests.items())
        },
        {
            k: summary(
                [t for t, *_ in v],
                sum(ok for _, ok, *_ in v),
                len(v),
                [f for *_, f, _ in v],
                [c for *_, c in v],
            )
            for k, v in jobs.items()
        },
    )


def bench_scenes(seeds: int) -> dict:
    """Algorithm 1 on the figure 4.11 scenes, over seeds; success = the expected branch."""
    robot = shipped_robot()
    out = {}
    for kind, make in SCENES.items():
        times, ok = [], 0
        for seed in range(seeds):
            scene = make(robot)
            planner = ManipulatorPlanner(
                robot, scene.world, PlannerSettings(seed=seed), rng=np.random.default_rng(seed)
            )
            started = time.perf_counter()
            try:
                result = PivotingPlan(planner)(scene.q0, scene.T_goal, 0.0)
                ok += kind.endswith(result.branch)
            except PlanningError:
                pass
            times.append(time.perf_counter() - started)
        out[kind] = summary(times, ok, seeds)
    return out


def table(title: str, rows: dict) -> str:
    """Readable table; budget failures and the runs with any when the rows count them."""
    budget = any("budget_failures" in r for r in rows.values())
    extra = f"{'budget fails':>14}{'runs failing':>14}{'cpu median [s]':>16}" if budget else ""
    lines = [title, f"{'':28}{'median [s]':>12}{'max [s]':>10}{'success':>9}{'runs':>6}{extra}"]
    for name, r in rows.items():
        median = f"{r['median_s']:.3f}" if r["median_s"] is not None else "-"
        worst = f"{r['max_s']:.3f}" if r["max_s"] is not None else "-"
        line = f"{name:28}{median:>12}{worst:>10}{r['success_rate']:>9.2f}{r['runs']:>6}"
        if budget:
            line += f"{r['budget_failures']:>14}{r['runs_failing_budget']:>14}"
            line += f"{r.get('cpu_median_s', float('nan')):>16.3f}"
        lines.append(line)
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--task", type=Path, default=ROOT / "tasks" / "refill.yaml")
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--out", type=Path, default=None)
    args = parser.parse_args()
    requests, jobs = bench_jobs(args.task, args.seeds)
    algorithm1 = bench_scenes(args.seeds)
    print(table("Requests of the chain (4.5), every grasp:", requests))
    print(table("\nAlgorithm 1 on figure 4.11 scenes (success = expected branch):", algorithm1))
    print(table(f"\nFull jobs (all grasps, all five requests), {args.seeds} seeds:", jobs))
    result = {"requests": requests, "algorithm1": algorithm1, "jobs": jobs, "seeds": args.seeds}
    if args.out is not None:
        args.out.write_text(strict_json.dumps(result, indent=2))


if __name__ == "__main__":
    main()
