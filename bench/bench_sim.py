"""Real-time factor of the embedded simulator: a held product on a moving arm, controllers in the loop.

The cell `cells/action_cube.yaml` holds product P_A in its `front` grasp; the arm streams
a 100 Hz sinusoidal joint trajectory (joints 1, 4, 6) while the grasp loop of chapter 3 runs
on every 500 Hz tactile sample: the slip observer and f_nLS (GraspEstimator) and the
slipping-avoidance law (3.50), whose force goes to the gripper's 50 Hz velocity interface.
Reports the median over several runs of simulated time / wall time (and / process CPU
time, which the other jobs of a shared machine disturb less), with the controllers in the
loop and for the plant alone (controllers replaced by a constant, firm grasp force).

The scene outside the pads (MuJoCo since the scene rules went): the shipped task's cell staged
with its stock (`tasks/refill.yaml`: products on the tray and the shelves) while the arm streams
the same swing, the scene ticking at 100 Hz; `stocked_scene` reports its median real-time
factor. It uses only what the simulator had before MuJoCo too (`simulated_cell`, `advance`), so
the same file measures an older checkout: `PYTHONPATH=<checkout> python bench/bench_sim.py`.

Also reports the median time to render one RGB-D frame of the cell with P_A on the tray
(the camera must keep up with a 30 Hz visual servo: under 33 ms).

    python bench/bench_sim.py [--runs 5] [--seconds 5] [--only stocked_scene]
"""

from __future__ import annotations

import argparse
import os
import statistics
import time
from pathlib import Path

import numpy as np

from runner import strict_json
from runner.api.observations import FINGERS, pad_wrench_on_object
from runner.backends.sim.plugin import simulated_cell
from runner.backends.sim.sim_backend import SimBackend
from runner.config.loader import ConfigLoader
from runner.registry import SkillRegistry
from skills.contact import ContactParams, LimitSurface, combine_fingers
from skills.contact.grasp_estimator import GraspEstimator
from skills.contact.slip_observer import WrenchMeasurement
from skills.contact.slipping_avoidance_controller import SlippingAvoidanceController

ROOT = Path(__file__).resolve().parent.parent
SAMPLE = 1.0 / 500.0  # tactile rate [s]
STREAM_EVERY = 5  # joint set-points at 100 Hz
FIRM_FORCE = 8.0  # [N] initial grasp force, kept in the plant-only case (holds P_A without slip)


def load(root: Path = ROOT):
    """The cell and the product P_A, validated."""
    loader = ConfigLoader(SkillRegistry())
    cell = loader.load(root / "cells" / "action_cube.yaml", "cell")
    product = loader.load(root / "objects" / "P_A.yaml", "object")
    if cell is None or product is None:
        raise SystemExit(f"config errors: {loader.issues}")
    return cell, product


def stocked_task(root: Path = ROOT):
    """The shipped task, validated: its cell and the stock its jobs and fixtures stage."""
    return ConfigLoader(SkillRegistry.default()).load_task(root / "tasks" / "refill.yaml")


def medians(runs: list[tuple[float, float]]) -> dict:
    """Median real-time and CPU-time factors of (wall, cpu) factor pairs, and the wall ones."""
    return {
        "median_real_time_factor": statistics.median(r[0] for r in runs),
        "median_cpu_time_factor": statistics.median(r[1] for r in runs),
        "runs_wall": [round(r[0], 2) for r in runs],
    }


def set_point(home: np.ndarray, t: float) -> np.ndarray:
    """Home plus a 0.5 Hz, 0.3 rad swing on joints 1, 4 and 6 [rad]."""
    q = home.copy()
    q[[0, 3, 5]] += 0.3 * np.sin(np.pi * t)
    return q


def measurement(backend: SimBackend) -> WrenchMeasurement:
    """One finger's share of the combined tactile wrench (B.6)-(B.8), remark 3.4."""
    parts = [
        pad_wrench_on_object(backend.finger_wrench(f), backend.T_grasp_finger(f)) for f in FINGERS
    ]
    w = combine_fingers(parts[0][0], parts[0][1], parts[1][0], parts[1][1]).per_finger()
    return WrenchMeasurement(w.f_t, w.tau_n, w.f_n)


def run_once(
    cell, product, ls: LimitSurface, seconds: float, controllers: bool
) -> tuple[float, float]:
    """(simulated s per wall s, simulated s per CPU s) of one run."""
    backend = SimBackend.from_cell(cell, seed=1)
    backend.attach_object(product, product.grasp("front").pose.matrix(), f_n=FIRM_FORCE)
    estimator = GraspEstimator(ContactParams(mu=product.mu, beta_A=product.beta_A), ls, fingers=2)
    controller = SlippingAvoidanceController()
    home = np.asarray(cell.robot.home)
    wall, cpu = time.perf_counter(), time.process_time()
    for k in range(round(seconds / SAMPLE)):
        if k % STREAM_EVERY == 0:
            backend.command_joint_positions(set_point(home, k * SAMPLE))
        backend.advance(SAMPLE)
        if controllers:
            estimate = estimator.step(SAMPLE, measurement(backend))
            backend.command_grasp_force(controller.step(SAMPLE, estimate).f_n)
    wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
    if backend.events():
        print(f"  note: {backend.events()}")
    return seconds / wall, seconds / cpu


def scene_once(loaded, seconds: float) -> tuple[float, float]:
    """(simulated s per wall s, per CPU s) of the stocked cell with the arm swinging, no grasp."""
    backend = simulated_cell(loaded, seed=1)
    home = np.asarray(loaded.cell.robot.home)
    backend.advance(SAMPLE)  # the scene is built on its first tick, outside the timed loop
    wall, cpu = time.perf_counter(), time.process_time()
    for k in range(round(seconds / SAMPLE)):
        if k % STREAM_EVERY == 0:
            backend.command_joint_positions(set_point(home, k * SAMPLE))
        backend.advance(SAMPLE)
    wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
    touched = [e for e in backend.events() if e.kind != "place"]
    if touched:
        print(f"  note: the swing touched the stock: {touched}")
    return seconds / wall, seconds / cpu


def camera_frame_ms(cell, product, frames: int = 10) -> float:
    """Median wall time [ms] of one RGB-D frame (fixtures and P_A on the tray, seen from home)."""
    backend = SimBackend.from_cell(cell, seed=1)
    backend.add_product("P_A", product, cell.fixture("pick_tray").T_world_top())
    times = []
    for _ in range(frames):
        backend.advance(1.0 / backend.camera.params.rate)
        start = time.perf_counter()
        backend.rgbd()
        times.append(1e3 * (time.perf_counter() - start))
    return statistics.median(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--seconds", type=float, default=5.0)
    parser.add_argument("--only", choices=["stocked_scene"], help="only this case")
    args = parser.parse_args()
    cell, product = load()
    ls = LimitSurface(cell.pad.k)  # built once (about 0.3 s), outside the timed loop
    report = {}
    cases = {
        "plant_and_controllers": lambda: run_once(cell, product, ls, args.seconds, True),
        "plant_only": lambda: run_once(cell, product, ls, args.seconds, False),
        "stocked_scene": lambda: scene_once(stocked_task(), args.seconds),
    }
    for name in [args.only] if args.only else cases:
        report[name] = medians([cases[name]() for _ in range(args.runs)])
    if not args.only:
        report["camera_frame_ms"] = camera_frame_ms(cell, product)
        report["target"] = 10.0
        report["target_met"] = report["plant_and_controllers"]["median_real_time_factor"] >= 10.0
    report["load_average_1min"] = os.getloadavg()[0]  # other jobs on the machine slow every number
    print(strict_json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
