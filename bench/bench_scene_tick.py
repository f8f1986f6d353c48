"""Cost of the MuJoCo scene tick in the shipped execution: skipped and stepped ticks, per tick.

Replays a pickled plan of `tasks/refill.yaml` (`--plan`, as bench_execution.py) and times each
100 Hz scene tick (SimBackend._scene_tick) in thread CPU time, split by whether it ran MuJoCo's
steps, next to the plant's own run_until between ticks. On a shared machine the absolute numbers
move with the load; `scene / plant` (the plant's code is the same in both checkouts) compares
two checkouts far more steadily. Run it for each, interleaved:

    PYTHONPATH=<checkout> python bench/bench_scene_tick.py --plan /tmp/refill.plan [--runs 3]
"""

from __future__ import annotations

import argparse
import collections
import pickle
import statistics
import tempfile
import time
from pathlib import Path

import runner.backends.sim.sim_backend as sim_backend
import runner.backends.sim.simulator as simulator
from runner.config import ConfigLoader
from runner.execution.task_run import run_task
from runner.registry import SkillRegistry


def _timed(cls, name: str, totals: collections.Counter, split=None) -> None:
    """Wrap cls.name to add its thread CPU time [s] and count to totals under name(:split)."""
    inner = getattr(cls, name)

    def timed(self, *args, **kwargs):
        start = time.thread_time()
        result = inner(self, *args, **kwargs)
        key = name + (split(self) if split else "")
        totals[key] += time.thread_time() - start
        totals[key + "#"] += 1
        return result

    setattr(cls, name, timed)


def _kind(backend) -> str:
    return ":skipped" if backend.physics.mj._skipped else ":stepped"


def once(plan_path: Path) -> None:
    """One execution of the plan (the wrapped methods add up their times)."""
    registry = SkillRegistry.default()
    loaded = ConfigLoader(registry).load_task(Path("tasks/refill.yaml"))
    plan = pickle.loads(plan_path.read_bytes())
    with tempfile.TemporaryDirectory() as runs:
        run_task(loaded, runs=Path(runs), registry=registry, plan=plan)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plan", type=Path, required=True)
    parser.add_argument("--runs", type=int, default=1)
    args = parser.parse_args()
    totals: collections.Counter = collections.Counter()
    _timed(sim_backend.SimBackend, "_scene_tick", totals, _kind)
    _timed(simulator.Simulator, "run_until", totals)
    ratios = []
    for _ in range(args.runs):
        totals.clear()
        once(args.plan)
        scene = totals["_scene_tick:skipped"] + totals["_scene_tick:stepped"]
        ratios.append(scene / totals["run_until"])
        for key in ("_scene_tick:skipped", "_scene_tick:stepped", "run_until"):
            n = totals[key + "#"]
            print(f"{key:20s} {totals[key]:6.2f} s  n {n:6d}  {1e6 * totals[key] / n:7.1f} us each")
        print(f"scene / plant {ratios[-1]:.3f}")
    print(f"median scene / plant {statistics.median(ratios):.3f}")


if __name__ == "__main__":
    main()
