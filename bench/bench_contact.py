"""Cost of the contact model's hot paths: fast LS per point, and one estimation + control step.

    .venv/bin/python bench/bench_contact.py

Targets: < 2 us per LS point in batch (issue 3); <= 20 us median per full step (CoR + observer +
f_nLS + slipping-avoidance controller) in Python (issue 17; issue 3 asked < 50). Medians over runs;
the last line times whole runs of the sequence in process time, which other jobs on a shared
machine disturb less than each step's wall time.
"""

from __future__ import annotations

import os
import statistics
import sys
import time

import numpy as np

from skills.contact import (
    ContactParams,
    GraspEstimator,
    LimitSurface,
    SlippingAvoidanceController,
    WrenchMeasurement,
    dry_wrench,
    friction_wrench,
)

RUNS = 7


def median_seconds(fn, repeat: int) -> float:
    samples = []
    for _ in range(RUNS):
        start = time.perf_counter()
        for _ in range(repeat):
            fn()
        samples.append((time.perf_counter() - start) / repeat)
    return statistics.median(samples)


def bench_batch(ls: LimitSurface) -> float:
    c = np.random.default_rng(0).uniform(-1e3, 1e3, 1_000_000)
    return median_seconds(lambda: (ls.ft_star(c), ls.tau_star(c)), 1) / c.size


def wrench_sequence(params: ContactParams, ls: LimitSurface) -> list[WrenchMeasurement]:
    """Held (inside the LS), then sliding (viscous branch), then no load: all three CoR branches."""
    held = dry_wrench(0.4, 1.0, 3.0, params, ls)
    sliding = friction_wrench(0.4, -0.5, 4.0, params, ls)
    rng = np.random.default_rng(1)
    seq = []
    for i in range(3000):
        base, f_n = (held, 6.0) if i < 1000 else (sliding, 4.0) if i < 2000 else ((0.0, 0.0), 4.0)
        noise = rng.normal(0.0, [0.005, 2e-5])
        seq.append(WrenchMeasurement(base[0] + noise[0], base[1] + noise[1], f_n))
    return seq


PHASES = {
    "held (inside LS)": slice(0, 1000),
    "sliding (viscous branch)": slice(1000, 2000),
    "no load (f_t noise only)": slice(2000, 3000),
}


def bench_step(params: ContactParams, ls: LimitSurface, dt: float) -> dict[str, float]:
    """Median per-step cost [s] overall and per phase, each step timed alone, over RUNS runs."""
    seq = wrench_sequence(params, ls)
    per_run = []
    for _ in range(RUNS):
        estimator = GraspEstimator(params, ls, fingers=2)
        controller = SlippingAvoidanceController()
        times = []
        for m in seq:
            start = time.perf_counter()
            controller.step(dt, estimator.step(dt, m))
            times.append(time.perf_counter() - start)
        per_run.append(times)
    result = {
        "all": statistics.median(statistics.median(t) for t in per_run),
        "best run": min(statistics.median(t) for t in per_run),
    }
    for name, span in PHASES.items():
        result[name] = statistics.median(statistics.median(t[span]) for t in per_run)
    return result


def bench_step_cpu(params: ContactParams, ls: LimitSurface, dt: float) -> tuple[float, float]:
    """(median, min) over RUNS runs of process time [s] per step, the whole sequence timed at once."""
    seq, per_step = wrench_sequence(params, ls), []
    for _ in range(RUNS):
        estimator, controller = GraspEstimator(params, ls, fingers=2), SlippingAvoidanceController()
        start = time.process_time()
        for m in seq:
            controller.step(dt, estimator.step(dt, m))
        per_step.append((time.process_time() - start) / len(seq))
    return statistics.median(per_step), min(per_step)


def main() -> None:
    params = ContactParams(mu=0.61, beta_A=4.4e5)
    start = time.perf_counter()
    ls = LimitSurface(params.k)
    build = time.perf_counter() - start
    print(f"command: {sys.executable} {' '.join(sys.argv)}")
    print(f"LimitSurface(k=4) table build: {build * 1e3:.0f} ms")
    print(
        f"fast LS, batch of 1e6 (f~* and tau~*): {bench_batch(ls) * 1e6:.3f} us per point (target < 2)"
    )
    print(
        f"fast LS, scalar star(): {median_seconds(lambda: ls.star(0.7), 20000) * 1e6:.2f} us per call"
    )
    for rate in (2000.0, 1000.0, 500.0):
        cost = bench_step(params, ls, 1.0 / rate)
        phases = ", ".join(f"{name} {cost[name] * 1e6:.1f}" for name in PHASES)
        print(
            f"full step at {rate:.0f} Hz (CoR + observer + f_nLS + controller): "
            f"{cost['all'] * 1e6:.1f} us median (target <= 20), best run {cost['best run'] * 1e6:.1f}; "
            f"by phase [us]: {phases}"
        )
    median, best = bench_step_cpu(params, ls, 1.0 / 500.0)
    print(
        f"full step at 500 Hz, process time of whole runs: {median * 1e6:.1f} us median, "
        f"best run {best * 1e6:.1f} (load average {os.getloadavg()[0]:.1f})"
    )


if __name__ == "__main__":
    main()
