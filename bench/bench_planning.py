"""Planning benchmark: median planning time and success rate per request kind and per full job, over seeds.

    .venv/bin/python bench/bench_planning.py [--task tasks/refill.yaml] [--seeds 5] [--out FILE.json]

Request kinds: R1..R5 of the chain (4.5) on the shipped task (also grouped by the Algorithm 1
branch that answered: "branch:standard" is the standard request), and the three branches of
Algorithm 1 on the figure 4.11 scenes of tests/planning/scenes.py. A full job is every grasp of the product
planned through all five requests (selection 'shortest', so no grasp is skipped). Targets on this
machine: a standard request under 0.2 s median, a full job under 3 s median.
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
from runner.planning.cell_scene import fixture_boxes, stock_boxes  # noqa: E402
from runner.planning.exceptions import PlanningError  # noqa: E402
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


def summary(times: list[float], successes: int, runs: int) -> dict:
    """Median, max and success rate."""
    return {
        "median_s": statistics.median(times) if times else None,
        "max_s": max(times) if times else None,
        "success_rate": successes / runs if runs else None,
        "runs": runs,
    }


def bench_jobs(task_path: Path, seeds: int) -> tuple[dict, dict]:
    """Per request kind R1..R5 and per job, over seeds."""
    loaded = ConfigLoader(SkillRegistry.default()).load_task(task_path)
    task, cell, library = loaded.task, loaded.cell, loaded.products
    requests: dict[str, list[tuple[float, bool]]] = defaultdict(list)
    jobs: dict[str, list[tuple[float, bool]]] = defaultdict(list)
    for seed in range(seeds):
        seeded = task.model_copy(
            update={
                "planner": task.planner.model_copy(update={"seed": seed, "selection": "shortest"})
            }
        )
        obstacles = fixture_boxes(cell) + stock_boxes(cell, task.stock, library)
        for job in task.jobs:
            started = time.perf_counter()
            plan = plan_job(seeded, job, library[job.product], cell, list(obstacles))
            jobs[job.name].append((time.perf_counter() - started, plan.feasible))
            for attempt in plan.attempts:
                for r in attempt.requests:
                    requests[r.name].append((r.planning_time, True))
                    requests[f"branch:{r.branch}"].append((r.planning_time, True))
                if attempt.failed_request is not None:
                    # the failed request's time is the attempt time minus the successful requests
                    spent = attempt.planning_time - sum(r.planning_time for r in attempt.requests)
                    requests[attempt.failed_request].append((spent, False))
    jobs["all jobs"] = [x for v in list(jobs.values()) for x in v]
    return (
        {
            k: summary([t for t, _ in v], sum(ok for _, ok in v), len(v))
            for k, v in sorted(requests.items())
        },
        {k: summary([t for t, _ in v], sum(ok for _, ok in v), len(v)) for k, v in jobs.items()},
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
    """Readable table."""
    lines = [title, f"{'':28}{'median [s]':>12}{'max [s]':>10}{'success':>9}{'runs':>6}"]
    for name, r in rows.items():
        median = f"{r['median_s']:.3f}" if r["median_s"] is not None else "-"
        worst = f"{r['max_s']:.3f}" if r["max_s"] is not None else "-"
        lines.append(f"{name:28}{median:>12}{worst:>10}{r['success_rate']:>9.2f}{r['runs']:>6}")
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
    print(table("\nFull jobs (all grasps, all five requests):", jobs))
    result = {"requests": requests, "algorithm1": algorithm1, "jobs": jobs, "seeds": args.seeds}
    if args.out is not None:
        args.out.write_text(strict_json.dumps(result, indent=2))


if __name__ == "__main__":
    main()
