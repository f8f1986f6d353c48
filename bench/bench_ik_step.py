"""IK step benchmark: process time of one DLS step, the step before its speed-up vs ik._step.

    .venv/bin/python bench/bench_ik_step.py [--rounds 7]

The old step is the reference copy tests/planning/test_ik.py checks the step against bit for bit.
Cases: 40 seeded random grasp-frame targets from random seeds (20 plain DLS, 20 with the limit
task), 10 states along each solve; the two are timed in alternation, medians over rounds [µs].
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
import timeit
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from runner.planning import ik  # noqa: E402
from tests.planning.test_ik import _reference_step  # noqa: E402
from tests.shipped import shipped_robot  # noqa: E402


def cases(robot) -> list[tuple]:
    """(problem, q, settings) along 40 seeded solves."""
    rng, arm, out = np.random.default_rng(12), robot.index.arm, []
    for settings in (ik.IKSettings(), ik.MARGIN_IK):
        for _ in range(20):
            T = robot.T_world_grasp(rng.uniform(robot.lower, robot.upper))
            q = robot.full_q(rng.uniform(robot.lower, robot.upper))
            p = ik._problem(robot, robot.grasp_frame, T, arm, settings)
            for _ in range(10):
                out.append((p, q, settings))
                q = ik._step(robot, q, p).q
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=7)
    args = parser.parse_args()
    robot = shipped_robot()
    steps = cases(robot)
    runs = {
        "old step": lambda: [_reference_step(robot, q, p, s) for p, q, s in steps],
        "ik._step": lambda: [ik._step(robot, q, p) for p, q, s in steps],
    }
    us: dict[str, list[float]] = {name: [] for name in runs}
    for _ in range(args.rounds):
        for name, run in runs.items():
            t = min(timeit.repeat(run, number=20, repeat=3, timer=time.process_time))
            us[name].append(t / 20 / len(steps) * 1e6)
    for name, v in us.items():
        print(f"{name:10} cpu median {statistics.median(v):6.2f} µs/step  (min {min(v):.2f})")


if __name__ == "__main__":
    main()
