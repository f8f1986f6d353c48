"""shelfbot's motion planner side by side with mplib 0.2.1 (SAPIEN's OMPL + FCL planner).

    .venv/bin/python bench/bench_planning_peers.py [--seeds 0 1 2] [--reps 3] [--out FILE.json]
        [--queries FILE.json] [--record-only | --reuse] [--iterations N] [--planner NAME]

1. Records the plain joint-space queries (arm joints, no path constraint) of dry runs of
   tasks/refill.yaml over the seeds (bench/planning_queries.py), written to --queries.
2. Creates mplib's own venv when missing (~/.cache/shelfbot/bench-mplib-venv, `python -m venv`
   + `pip install mplib==0.2.1`; the project's venv is untouched) and starts
   bench/mplib_worker.py in it, fed the query file.
3. Gives each query to both planners: the same URDF, an SRDF disabling exactly the link pairs
   shelfbot skips, the same boxes inflated by the clearance, the held product attached to the
   grasp frame, simplified: mplib RRTConnect at OMPL's default range (a fifth of the extent),
   shelfbot the recorded task's planner (--planner overrides it) at its own tree step
   (PlannerSettings.range), searching from all goals at once. Only the planning call is timed
   (shelfbot: `ManipulatorPlanner.plan_path`, its straight-line try included; mplib:
   `OMPLPlanner.plan`), interleaved, --reps repetitions, CPU time (both single-threaded).
   shelfbot stops after the recorded iteration budget (--iterations overrides it), mplib after
   the recorded guard time (30 s by default). A box inflated by the clearance is a little larger
   than shelfbot's margin at its edges and corners (a square, not a rounded, offset).
Prints one line per query class (R1, R4, others, all) that begins with the class and ends with
the median ratio shelfbot/mplib of per-query median CPU times; success rates, median path
lengths [rad] (arm joints) and the share of mplib paths that pass shelfbot's dense re-check.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "bench"))

from planning_queries import rebuild, record, robot_description  # noqa: E402

from runner import strict_json  # noqa: E402
from runner.config.loader import ConfigLoader  # noqa: E402
from runner.config.task import PLANNERS  # noqa: E402
from runner.planning.exceptions import PlanningError  # noqa: E402
from runner.planning.trajectory_check import dense_samples  # noqa: E402
from runner.registry import SkillRegistry  # noqa: E402
from runner.robot import Robot  # noqa: E402

MPLIB = "mplib==0.2.1"
VENV = (
    Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache"))
    / "shelfbot"
    / ("bench-mplib-venv")
)
CLASSES = ("R1", "R4", "others", "all", "R4 both solved")


def mplib_python() -> Path:
    """mplib's venv interpreter, the venv created (with mplib installed) when missing."""
    python = VENV / "bin" / "python"
    check = [str(python), "-c", "import mplib"]
    if python.exists() and subprocess.run(check, capture_output=True).returncode == 0:
        return python
    print(f"creating {VENV} with {MPLIB} (once)", flush=True)
    subprocess.run([sys.executable, "-m", "venv", str(VENV)], check=True)
    subprocess.run([str(python), "-m", "pip", "install", "-q", MPLIB], check=True)
    return python


def srdf(pairs: list, path: Path) -> Path:
    """An SRDF disabling the collision checks of `pairs` (link names)."""
    lines = ['<?xml version="1.0"?>', '<robot name="shelfbot">']
    lines += [
        f'  <disable_collisions link1="{a}" link2="{b}" reason="shelfbot"/>' for a, b in pairs
    ]
    path.write_text("\n".join([*lines, "</robot>", ""]))
    return path


def path_length(path: np.ndarray) -> float:
    """Joint-space length of a path [n, 7] (arm joints) [rad]."""
    return float(np.linalg.norm(np.diff(path, axis=0), axis=1).sum()) if len(path) > 1 else 0.0


class Shelfbot:
    """shelfbot's side: each query's planner built once, the plan_path call timed."""

    def __init__(self, robot, queries: list[dict], overrides: dict) -> None:
        self.robot = robot
        self.rebuilt = [rebuild(robot, q) for q in queries]
        for planner, _, _ in self.rebuilt:
            planner.settings = replace(planner.settings, **overrides)

    def plan(self, index: int) -> dict:
        """One timed planning call; the seed is the query's, so every repetition is the same."""
        planner, q0, goals = self.rebuilt[index]
        arm = self.robot.index.arm
        wall, cpu = time.perf_counter(), time.process_time()
        try:
            path = planner.plan_path(q0, goals, arm)[:, arm]
            ok = True
        except PlanningError:
            path, ok = np.zeros((0, len(arm))), False
        cpu, wall = time.process_time() - cpu, time.perf_counter() - wall
        return {"ok": ok, "wall": wall, "cpu": cpu, "path": path.tolist()}

    def dense_valid(self, index: int, path: list) -> bool:
        """Whether a path passes shelfbot's dense re-check (0.01 rad) in the query's world."""
        planner, q0, _ = self.rebuilt[index]
        if len(path) == 0:
            return False
        valid = planner.validity(q0, self.robot.index.arm)
        _, qs = dense_samples(np.arange(len(path), dtype=float), np.asarray(path))
        return all(valid(q) for q in qs)


class Mplib:
    """mplib's side: the worker process in mplib's venv."""

    def __init__(self, python: Path, query_file: Path, srdf_file: Path) -> None:
        worker = ROOT / "bench" / "mplib_worker.py"
        self.process = subprocess.Popen(
            [str(python), str(worker), str(query_file), str(srdf_file)],
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            text=True,
        )
        json.loads(self.process.stdout.readline())

    def plan(self, index: int) -> dict:
        """One timed planning call in the worker."""
        self.process.stdin.write(f"{index}\n")
        self.process.stdin.flush()
        return json.loads(self.process.stdout.readline())

    def close(self) -> None:
        """End the worker."""
        self.process.stdin.close()
        self.process.wait(timeout=30)


def class_of(label: str) -> str:
    """R1 and R4 by themselves, the other requests together."""
    return label if label in ("R1", "R4") else "others"


def in_class(row: dict, name: str) -> bool:
    """Whether a query's row belongs to a printed class ("R4 both solved": an R4 query both
    planners solved in every repetition, so that the ratio compares two successes)."""
    if name == "all":
        return True
    if name == "R4 both solved":
        solved = row["shelfbot"]["success"] == row["mplib"]["success"] == 1.0
        return class_of(row["class"]) == "R4" and solved
    return class_of(row["class"]) == name


def run(shelfbot: Shelfbot, mplib: Mplib, n: int, reps: int) -> list[dict]:
    """Interleaved repetitions: per query, shelfbot then mplib, `reps` times over all queries."""
    runs: list[dict] = [{"shelfbot": [], "mplib": []} for _ in range(n)]
    for rep in range(reps):
        for i in range(n):
            first, second = (shelfbot, mplib) if (i + rep) % 2 == 0 else (mplib, shelfbot)
            for side in (first, second):
                name = "shelfbot" if side is shelfbot else "mplib"
                runs[i][name].append(side.plan(i))
        print(f"  repetition {rep + 1}/{reps} done", flush=True)
    return runs


def per_query(shelfbot: Shelfbot, index: int, runs: dict) -> dict:
    """Medians of one query over its repetitions."""
    out = {}
    for side in ("shelfbot", "mplib"):
        r = runs[side]
        lengths = [path_length(np.asarray(x["path"])) for x in r if x["ok"]]
        out[side] = {
            "cpu": statistics.median(x["cpu"] for x in r),
            "wall": statistics.median(x["wall"] for x in r),
            "success": sum(x["ok"] for x in r) / len(r),
            "length": statistics.median(lengths) if lengths else None,
        }
    dense = [shelfbot.dense_valid(index, x["path"]) for x in runs["mplib"] if x["ok"]]
    out["mplib"]["dense_valid"] = sum(dense) / len(dense) if dense else None
    out["ratio"] = out["shelfbot"]["cpu"] / out["mplib"]["cpu"]
    return out


def summary(rows: list[dict]) -> dict:
    """Medians over the queries of one class."""

    def med(side: str, key: str) -> float | None:
        values = [r[side][key] for r in rows if r[side][key] is not None]
        return statistics.median(values) if values else None

    return {
        "queries": len(rows),
        "ratio": statistics.median(r["ratio"] for r in rows),
        **{f"{s}_{k}": med(s, k) for s in ("shelfbot", "mplib") for k in ("cpu", "wall")},
        **{
            f"{s}_success": statistics.mean(r[s]["success"] for r in rows)
            for s in ("shelfbot", "mplib")
        },
        **{f"{s}_length": med(s, "length") for s in ("shelfbot", "mplib")},
        "mplib_dense_valid": med("mplib", "dense_valid"),
    }


def line(name: str, s: dict) -> str:
    """One class: begins with the class, ends with the ratio."""
    return (
        f"{name:15} n={s['queries']:3}  shelfbot {s['shelfbot_cpu'] * 1e3:7.1f} ms"
        f" ok {s['shelfbot_success']:.2f} len {s['shelfbot_length']:.2f}  |  mplib "
        f"{s['mplib_cpu'] * 1e3:7.1f} ms ok {s['mplib_success']:.2f} len {s['mplib_length']:.2f}"
        f" dense-ok {s['mplib_dense_valid']:.2f}  |  ratio {s['ratio']:.2f}"
    )


def recorded(task: Path, query_file: Path) -> tuple[list[dict], Robot, dict]:
    """The queries, robot and robot description of an earlier recording."""
    data = json.loads(query_file.read_text())
    cell = ConfigLoader(SkillRegistry.default()).load_task(task).cell
    print(f"reusing {len(data['queries'])} queries of {query_file}")
    return data["queries"], Robot.from_cell(cell), data["robot"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--task", type=Path, default=ROOT / "tasks" / "refill.yaml")
    parser.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    parser.add_argument("--reps", type=int, default=3)
    parser.add_argument("--queries", type=Path, default=Path("/tmp/shelfbot_peer_queries.json"))
    parser.add_argument("--out", type=Path, default=None)
    parser.add_argument("--record-only", action="store_true")
    parser.add_argument("--reuse", action="store_true", help="plan the --queries file's queries")
    parser.add_argument(
        "--iterations", type=int, default=None, help="shelfbot's budget instead of the recorded one"
    )
    parser.add_argument(
        "--planner", choices=PLANNERS, default=None, help="shelfbot's planner, not the recorded one"
    )
    args = parser.parse_args()
    if args.reuse and args.queries.exists():
        queries, robot, description = recorded(args.task, args.queries)
    else:
        queries, robot, spent = record(args.task, args.seeds)
        print(f"recorded {len(queries)} queries from dry runs, seeds {args.seeds} ({spent:.1f} s)")
        description = robot_description(robot, rebuild(robot, queries[0])[0].world)
        args.queries.write_text(json.dumps({"robot": description, "queries": queries}))
    if args.record_only:
        return
    srdf_file = srdf(description["disabled_pairs"], args.queries.with_suffix(".srdf"))
    mplib = Mplib(mplib_python(), args.queries, srdf_file)
    overrides = {"iterations": args.iterations, "planner": args.planner}
    shelfbot = Shelfbot(robot, queries, {k: v for k, v in overrides.items() if v is not None})
    try:
        runs = run(shelfbot, mplib, len(queries), args.reps)
    finally:
        mplib.close()
    rows = [
        per_query(shelfbot, i, r) | {"class": q["class"]}
        for i, (q, r) in enumerate(zip(queries, runs))
    ]
    classes = {c: [r for r in rows if in_class(r, c)] for c in CLASSES}
    summaries = {c: summary(v) for c, v in classes.items() if v}
    for name, s in summaries.items():
        print(line(name, s))
    if args.out is not None:
        result = {
            "seeds": args.seeds,
            "reps": args.reps,
            "iterations": args.iterations,
            "planner": args.planner,
            "classes": summaries,
            "queries": rows,
        }
        args.out.write_text(strict_json.dumps(result, indent=2))


if __name__ == "__main__":
    main()
