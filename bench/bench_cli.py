"""Start-up cost of the command line: wall and CPU time of `shelfbot` calls as real subprocesses.

Runs each command --runs times (after one warm-up call that compiles the bytecode and fills
the disk cache) from the repository root with this interpreter, `python -m runner ...`, so it
measures this checkout's code, and reports the median and the minimum wall time [s] and the
median CPU time (user + system) [s] of the child. The minimum is the unloaded cost on a shared
machine. Target: `validate tasks objects cells` under 1 s wall on an idle machine. Also times the
refusal (exit 2) of the hostile fixtures of tests/config/project/bad/ (an alias bomb, a file over
the byte limit, a 3000-deep list), which the tests check for their located error, not their speed.

    python bench/bench_cli.py [--runs 7]
"""

from __future__ import annotations

import argparse
import json
import resource
import shlex
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
TARGET = 1.0  # [s] wall of `validate tasks objects cells`, idle machine
COMMANDS = (("validate", "tasks", "objects", "cells"), ("--help",), ("skills",))
HOSTILE = tuple(
    ("validate", f"tests/config/project/bad/{name}.yaml")
    for name in ("alias_bomb", "large_file", "deep_nesting")
)


def children_cpu() -> float:
    """User + system CPU time [s] of the finished child processes so far."""
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def once(argv: list[str], expect: int = 0) -> tuple[float, float]:
    """Wall and CPU time [s] of one call; raises when the command exits other than `expect`."""
    cpu, started = children_cpu(), time.perf_counter()
    done = subprocess.run(argv, cwd=ROOT, capture_output=True, text=True)
    wall = time.perf_counter() - started
    if done.returncode != expect:
        raise SystemExit(f"{shlex.join(argv)} exited {done.returncode}:\n{done.stderr}")
    return wall, children_cpu() - cpu


def measure(args: tuple[str, ...], runs: int, expect: int = 0) -> dict:
    """Medians (and the minimum wall) [s] of `runs` calls of `python -m runner *args`."""
    argv = [sys.executable, "-m", "runner", *args]
    once(argv, expect)  # warm-up: bytecode and disk cache
    times = [once(argv, expect) for _ in range(runs)]
    walls = [wall for wall, _ in times]
    return {
        "command": f"cd {shlex.quote(str(ROOT))} && {shlex.join(argv)}",
        "median_wall": statistics.median(walls),
        "min_wall": min(walls),
        "median_cpu": statistics.median(cpu for _, cpu in times),
        "runs": runs,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=7)
    args = parser.parse_args()
    results = {" ".join(c): measure(c, args.runs) for c in COMMANDS}
    results |= {" ".join(c): measure(c, args.runs, expect=2) for c in HOSTILE}
    for name, r in results.items():
        print(
            f"shelfbot {name:<50} wall median {r['median_wall']:.3f} s (min {r['min_wall']:.3f} s), "
            f"cpu median {r['median_cpu']:.3f} s over {r['runs']} runs\n"
            f"    reproduce: {r['command']}"
        )
    validate = results[" ".join(COMMANDS[0])]
    report = {
        "results": results,
        "target_wall": TARGET,
        "target_met": validate["median_wall"] < TARGET,
    }
    print(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
