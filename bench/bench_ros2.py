"""The ros2 backend's link through loopback DDS: round-trip latency, loop rate, stream rates.

1. Latency: a JointState (7 joints) sent to an echo in another process and back, on a DDS
   domain of its own (loopback only); the round trip per message [ms] at 500 Hz (median, p95,
   max), one way ~ half.
2. Loop: `shelfbot ros2 sim-driver` (another process) serving the shipped cell, a Ros2Backend
   holding the home position at the 500 Hz control rate for `--seconds` of its clock: ticks per
   wall second, late ticks, received messages per second of each stream, RGB-D frame latency
   (rgbd() call to a frame stamped after it) [ms], the driver's real-time factor.

Medians over `--runs` runs; other load on the machine (the 2 shared cores) lowers every figure.

    python bench/bench_ros2.py [--runs 3] [--seconds 5] [--pings 2000]
"""

from __future__ import annotations

import argparse
import multiprocessing
import os
import signal
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
CELL = ROOT / "cells" / "action_cube.yaml"


def _echo(domain_id: int, count: int) -> None:
    """Send back every ping as a pong (the other process of the latency test)."""
    from runner.backends.ros2 import messages as msg
    from runner.backends.ros2.participant import Participant, qos, take

    link = Participant(domain_id)
    reliable = qos("reliable", 100)
    ping = link.reader("bench/ping", msg.JointState, reliable)
    pong = link.writer("bench/pong", msg.JointState, reliable)
    done, deadline = 0, time.monotonic() + 60
    while done < count and time.monotonic() < deadline:
        for message in take(ping):
            pong.write(message)
            done += 1
        time.sleep(0.0001)


def latency(domain_id: int, pings: int) -> dict:
    """Round-trip times [ms] of `pings` JointStates at 500 Hz through an echo process."""
    from runner.backends.ros2 import conversions as conv
    from runner.backends.ros2 import messages as msg
    from runner.backends.ros2.participant import Participant, qos, take

    echo = multiprocessing.get_context("spawn").Process(target=_echo, args=(domain_id, pings))
    echo.start()
    link = Participant(domain_id)
    reliable = qos("reliable", 100)
    out = link.writer("bench/ping", msg.JointState, reliable)
    back = link.reader("bench/pong", msg.JointState, reliable)
    time.sleep(1.0)  # discovery
    rtt, names, q = [], tuple(f"j{i}" for i in range(7)), np.zeros(7)
    for _ in range(pings):
        sent = time.perf_counter()
        out.write(conv.joint_state(sent, names, q, q))
        while not (got := take(back)) and time.perf_counter() - sent < 0.5:
            pass
        if got:
            rtt.append((time.perf_counter() - conv.seconds(got[-1].header.stamp)) * 1e3)
        time.sleep(max(0.0, 0.002 - (time.perf_counter() - sent)))
    echo.join(timeout=10)
    return {
        "rtt_median_ms": statistics.median(rtt),
        "rtt_p95_ms": float(np.percentile(rtt, 95)),
        "rtt_max_ms": max(rtt),
        "lost": pings - len(rtt),
    }


def _driver(domain_id: int) -> subprocess.Popen:
    env = dict(os.environ, PYTHONPATH=str(ROOT), ROS_DOMAIN_ID=str(domain_id))
    driver = subprocess.Popen(
        [sys.executable, "-m", "runner", "ros2", "sim-driver", str(CELL)],
        env=env,
        stderr=subprocess.PIPE,
        text=True,
    )
    driver.stderr.readline()  # "serving ..."
    return driver


def loop(domain_id: int, seconds: float) -> dict:
    """The control loop at 500 Hz against a sim-driver process for `seconds` [s] of its clock."""
    from runner.backends.ros2.plugin import ros2_backend, with_domain
    from runner.config import ConfigLoader
    from runner.registry import SkillRegistry

    driver = _driver(domain_id)
    try:
        cell = with_domain(ConfigLoader(SkillRegistry()).load(CELL, "cell"), domain_id)
        backend = ros2_backend(cell)
        backend.connect()
        counts0 = {n: s.count for n, s in backend.inputs.items()}
        wall, t0 = time.perf_counter(), backend.time()
        q = backend.joint_state().position
        while backend.time() - t0 < seconds:
            backend.command_joint_positions(q)
            backend.advance(0.002)
        wall, simulated = time.perf_counter() - wall, backend.time() - t0
        frames = []
        for _ in range(5):
            asked = time.perf_counter()
            backend.rgbd()
            frames.append((time.perf_counter() - asked) * 1e3)
        stats = backend.clock.stats()
        rates = {n: (s.count - counts0[n]) / wall for n, s in backend.inputs.items()}
        backend.close()
    finally:
        driver.send_signal(signal.SIGINT)
        driver.communicate(timeout=30)
    return {
        "ticks_per_wall_s": stats.ticks / wall,
        "late_ticks": stats.late,
        "ticks": stats.ticks,
        "driver_real_time_factor": simulated / wall,
        "rgbd_wait_median_ms": statistics.median(frames),
        **{f"rate_{n.replace('/', '_')}_hz": r for n, r in rates.items()},
    }


def median_of(runs: list[dict]) -> dict:
    return {k: statistics.median(r[k] for r in runs) for k in runs[0]}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--seconds", type=float, default=5.0)
    parser.add_argument("--pings", type=int, default=2000)
    args = parser.parse_args()
    base = 100 + os.getpid() % 60  # domain ids stay <= 232
    lat = median_of([latency(base + i, args.pings) for i in range(args.runs)])
    rate = median_of([loop(base + 30 + i, args.seconds) for i in range(args.runs)])
    print(f"medians over {args.runs} runs")
    for key, value in {**lat, **rate}.items():
        print(f"  {key:40s} {value:10.3f}")


if __name__ == "__main__":
    main()
