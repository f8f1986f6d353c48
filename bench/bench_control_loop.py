"""What one control-loop step costs in a free motion: nothing held, no grasp controller.

The shipped cell's arm streams a swing (joints 1, 4 and 6, 0.2 rad at 1 rad/s) through
`ControlLoop.follow`, then holds still, with the collision world checked every 20 ms: one
step is a 4 ms set-point (FREE_PERIOD) and two double plant steps (arm servo, gripper,
tactile samples). Reported per step, median CPU time over several runs [us], without the
scene (the simulator's own loop) and with the refill cell's MuJoCo scene ticking at 100 Hz,
each with a SHA-256 of the trace: two checkouts printing the same hash stepped the same numbers.

    PYTHONPATH=<checkout> python bench/bench_control_loop.py [--runs 5] [--seconds 4]
"""

from __future__ import annotations

import argparse
import hashlib
import os
import statistics
import time
from pathlib import Path

import numpy as np

from runner.backends.sim.sim_backend import SimBackend
from runner.config import ConfigLoader
from runner.execution.control_loop import ControlLoop
from runner.execution.execution_trace import ExecutionTrace
from runner.execution.joint_reference import CommandState
from runner.registry import SkillRegistry
from runner.robot import Robot
from runner.world import World

ROOT = Path(__file__).resolve().parent.parent
TACTILE_PERIOD = 1.0 / 500.0  # [s]
SWING = 0.2  # amplitude on joints 1, 4 and 6 [rad]
HOLD = 1.0  # still after the swing [s]


def once(cell, seconds: float, scene: bool) -> tuple[float, int, str]:
    """(CPU time per step [s], steps, hash of the trace) of one swing and hold."""
    backend = SimBackend.from_cell(cell, seed=0)
    if not scene:
        backend.scene = None
    robot = Robot.from_cell(cell)
    trace = ExecutionTrace()
    loop = ControlLoop(backend, robot, TACTILE_PERIOD, trace)
    loop.world = World(robot, [])
    q0 = backend.joint_state().position.copy()
    amp = np.zeros_like(q0)
    amp[[0, 3, 5]] = SWING
    cpu = time.process_time()
    loop.follow(
        lambda t: CommandState(q0 + amp * np.sin(t), amp * np.cos(t), -amp * np.sin(t)), seconds
    )
    loop.hold(HOLD)
    cpu = time.process_time() - cpu
    digest = hashlib.sha256(np.array(trace.q_meas).tobytes() + np.array(trace.t).tobytes())
    return cpu / len(trace.t), len(trace.t), digest.hexdigest()[:12]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--seconds", type=float, default=4.0)
    parser.add_argument("--task", type=Path, default=ROOT / "tasks" / "refill.yaml")
    args = parser.parse_args()
    cell = ConfigLoader(SkillRegistry.default()).load_task(args.task).cell
    for scene in (False, True):
        runs = [once(cell, args.seconds, scene) for _ in range(args.runs)]
        per_step = [r[0] * 1e6 for r in runs]
        print(
            f"free step {'with' if scene else 'without'} the scene: {statistics.median(per_step):.1f}"
            f" us median CPU, best {min(per_step):.1f}, {runs[0][1]} steps; trace {runs[0][2]}"
            f" (load {os.getloadavg()[0]:.1f})"
        )


if __name__ == "__main__":
    main()
