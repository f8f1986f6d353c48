"""What one control-loop step costs while a product is held: the grasp controller on every sample.

The shipped plan's first job holds its product at the end of its lift (R3, grasped with 6 N, no
scene): the loop streams a small swing of joints 1 and 6 (0.05 rad) for --seconds, then holds
0.5 s, with the grasp controller (estimator, slipping avoidance) and the trace on every 2 ms
sample and the collision world checked every 20 ms. Per step: median process time over --runs
[us] (the plant's two 1 ms steps included: compare checkouts of the same plant), the series'
JobSeries.from_trace [ms], and a hash of the measured joints, f_n and c~ (two checkouts printing
the same hash stepped the same numbers):

    PYTHONPATH=<checkout> python bench/bench_held_loop.py --plan /tmp/refill.plan [--runs 5]
"""

from __future__ import annotations

import argparse
import hashlib
import os
import pickle
import statistics
import time
from pathlib import Path

import numpy as np

from runner.backends.sim.sim_backend import SimBackend
from runner.config import ConfigLoader
from runner.execution.control_loop import ControlLoop
from runner.execution.execution_trace import ExecutionTrace
from runner.execution.joint_reference import CommandState
from runner.execution.run_series import JobSeries
from runner.registry import SkillRegistry
from runner.robot import Robot
from runner.world import World
from skills.contact import LimitSurface
from skills.modal_grasp import GraspControlConfig, ModalGraspController

ROOT = Path(__file__).resolve().parent.parent
SWING = 0.05  # amplitude on joints 1 and 6 [rad]
HOLD = 0.5  # still after the swing [s]


def once(loaded, plan, robot: Robot, ls: LimitSurface, seconds: float) -> tuple:
    """(process time per step [s], from_trace [s], hash, steps) of one held swing and hold."""
    cell, job = loaded.cell, plan.jobs[0]
    product = loaded.products[loaded.task.jobs[0].product]
    lift = next(r for r in job.chosen.requests if r.name == "R3")
    backend = SimBackend.from_cell(cell, seed=2, q0=lift.segments[-1].q_end)
    backend.scene = None
    backend.attach_object(product, product.grasp(job.chosen_grasp).pose.matrix(), f_n=6.0)
    config = GraspControlConfig.from_configs(product, cell, 1.1, 10.0, 7.0, 250.0)
    trace = ExecutionTrace()
    loop = ControlLoop(backend, robot, 0.002, trace)
    loop.controller = ModalGraspController(config, backend.T_grasp_finger, ls)
    loop.holding, loop.world = True, World(robot, [])
    q0 = loop.command.q.copy()
    amp = np.zeros_like(q0)
    amp[[0, 5]] = SWING
    cpu = time.process_time()
    loop.follow(
        lambda t: CommandState(q0 + amp * np.sin(t), amp * np.cos(t), -amp * np.sin(t)), seconds
    )
    loop.hold(HOLD)
    cpu = time.process_time() - cpu
    series_cpu = time.process_time()
    series = JobSeries.from_trace(trace)
    series_cpu = time.process_time() - series_cpu
    signals = np.array(trace.q_meas).tobytes() + series.f_n.tobytes() + series.c_tilde.tobytes()
    return cpu / len(trace.t), series_cpu, hashlib.sha256(signals).hexdigest()[:12], len(trace.t)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plan", type=Path, required=True, help="a pickled plan of the task")
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--seconds", type=float, default=2.0)
    parser.add_argument("--task", type=Path, default=ROOT / "tasks" / "refill.yaml")
    args = parser.parse_args()
    loaded = ConfigLoader(SkillRegistry.default()).load_task(args.task)
    plan = pickle.loads(args.plan.read_bytes())
    robot, ls = Robot.from_cell(loaded.cell), LimitSurface(loaded.cell.pad.k)
    runs = [once(loaded, plan, robot, ls, args.seconds) for _ in range(args.runs)]
    per_step = [r[0] * 1e6 for r in runs]
    print(
        f"held step: {statistics.median(per_step):.1f} us median CPU, best {min(per_step):.1f},"
        f" {runs[0][3]} steps; from_trace {1e3 * statistics.median(r[1] for r in runs):.2f} ms;"
        f" trace {runs[0][2]} (load {os.getloadavg()[0]:.1f})"
    )


if __name__ == "__main__":
    main()
