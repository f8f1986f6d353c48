"""Observer experiment of thesis section 3.4.1 (table 3.1, figure 3.5) on the embedded simulator.

A resin block is held still by the gripper, off its centre of mass; the grasp force is
ramped from 9 N down to 6 N at 3 N/s so the block pivots under gravity, then stops as its
gravity torque shrinks. The slip observer (3.32)-(3.33) with the gains of table 3.1 runs on
the simulated tactile wrenches; the simulator's true rotation plays the IMU. The plant is the
cell's `sim:` truth holding a block of its own μ, β_A; the controller believes the cell's `pad:`
and, by default, the μ, β_A the rub calibration of appendix B.2 measures on that plant
(`--params copied` hands it the plant's truth instead; metrics.json says which, under
`controller_params_source`, and the peak ratio ω̂ peak / true peak as `peak_ratio`).

    python examples/observer_experiment.py --out runs/observer [--params copied]

Decision (thesis inconsistency): with table 3.1 and k = 4 the two pads hold
2 tau_nmax(6 N) = 0.035 N m > 0.03 N m, so at "about 0.03 N m" nothing would slide
between 9 N and 6 N per pad (and at 9 N in total, B.8, it would slide from the start).
The block here keeps the thesis' ramp and carries a larger gravity torque
(0.045 N m) so that the slip happens during the ramp, as in figure 3.5.
This module also holds the bench shared by the other two examples of chapter 3.
"""

from __future__ import annotations

import argparse
import math
import sys
from dataclasses import dataclass, field
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from calibrated_bench import Bench, Source, make_bench, plant_report, still_gripper  # noqa: E402

from runner import strict_json  # noqa: E402
from runner.api.observations import FINGERS, pad_wrench_on_object  # noqa: E402
from runner.backends.sim.simulator import Simulator  # noqa: E402
from runner.backends.sim.tactile_sensor import T_grasp_tactile  # noqa: E402
from skills.contact import GraspWrench, combine_fingers  # noqa: E402
from skills.contact.cor_solver import CorSolverConfig  # noqa: E402
from skills.contact.grasp_estimator import GraspEstimate, GraspEstimator  # noqa: E402
from skills.contact.slip_observer import WrenchMeasurement  # noqa: E402

SAMPLE = 1.0 / 500.0  # tactile rate [s]
OBSERVER_SUBSTEPS = 4  # the observer runs at 2 kHz on each 500 Hz sample (FACTS)
WARM_UP = 0.5  # [s] the estimator runs on the still block before the experiment starts
# Pad plane vertical: grasp x horizontal (approach), grasp y up, grasp z (pivot axis) horizontal.
R_WORLD_GRASP = np.column_stack([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])


def bench(setup: Bench, f_n: float, seed: int, carried: float = 0.0) -> Simulator:
    """The still gripper of section 3.4.1 holding the block with f_n [N] per pad, a support
    carrying the share `carried` [-] of its weight."""
    return still_gripper(setup, R_WORLD_GRASP, f_n, seed, carried)


def estimator_for(setup: Bench) -> GraspEstimator:
    """The controller's estimator: its contact parameters, the cell's believed pad σ0 and the
    sensor's stated torque noise as the floor of "tau_n ~ 0"."""
    cell = setup.cell
    return GraspEstimator(
        setup.controller,
        sigma0=cell.pad.sigma0,
        fingers=2,
        cor_config=CorSolverConfig(torque_eps=cell.tactile.torque_noise),
    )


def grasp_wrench(sim: Simulator) -> GraspWrench:
    """Both fingers' latest samples combined as (B.6)-(B.8)."""
    parts = [
        pad_wrench_on_object(sim.finger_wrench(f), T_grasp_tactile(f, sim.gripper.width))
        for f in FINGERS
    ]
    return combine_fingers(parts[0][0], parts[0][1], parts[1][0], parts[1][1])


def warm_up(estimator: GraspEstimator, sim: Simulator, duration: float = WARM_UP) -> None:
    """The estimator on the still block for `duration` [s] before the experiment's start: it runs
    from the grip on, as on the robot, so its start-up transient is not taken for a slip."""
    end = sim.time + duration
    while sim.time < end:
        sim.advance(SAMPLE)
        estimate(estimator, sim)


def estimate(estimator: GraspEstimator, sim: Simulator) -> GraspEstimate:
    """One 500 Hz sample through the estimator at its 2 kHz rate (sample held)."""
    w = grasp_wrench(sim).per_finger()
    m = WrenchMeasurement(w.f_t, w.tau_n, w.f_n)
    for _ in range(OBSERVER_SUBSTEPS):
        out = estimator.step(SAMPLE / OBSERVER_SUBSTEPS, m)
    return out


@dataclass
class Trace:
    """Time series of one run, appended per sample."""

    columns: dict[str, list[float]] = field(default_factory=dict)
    start: float = 0.0  # simulated time [s] of the experiment's start (after the let-go)

    def add(self, **values: float) -> None:
        for key, value in values.items():
            self.columns.setdefault(key, []).append(float(value))

    def __getitem__(self, key: str) -> np.ndarray:
        return np.asarray(self.columns[key])


def record(trace: Trace, sim: Simulator, est: GraspEstimate, **extra: float) -> None:
    """The truth (the IMU's role) next to the estimate; t [s] from the experiment's start."""
    obj = sim.object
    trace.add(
        t=sim.time - trace.start,
        omega=obj.twist().omega,
        theta=obj.theta,
        omega_hat=est.omega_hat,
        f_n=sim.measured_force(),
        tau_n=2.0 * est.tau_n,
        g=est.g,
        y=est.y,
        c_tilde=est.c_tilde,
        held=obj.held,
        **extra,
    )


def ramp(t: float, start: float, f0: float, f1: float, rate: float) -> float:
    """f0 until `start` [s], then towards f1 at `rate` [N/s]."""
    return (
        f0
        if t < start
        else max(f1, f0 - rate * (t - start))
        if f1 < f0
        else min(f1, f0 + rate * (t - start))
    )


def run(setup: Bench, seed: int, duration: float = 6.0) -> Trace:
    """The experiment: 9 N for 1 s, down to 6 N at 3 N/s, hold."""
    sim = bench(setup, 9.0, seed)
    estimator = estimator_for(setup)
    warm_up(estimator, sim)
    trace = Trace(start=sim.time)
    while sim.time - trace.start < duration:
        sim.command_grasp_force(ramp(sim.time - trace.start, 1.0, 9.0, 6.0, 3.0))
        sim.advance(SAMPLE)
        record(trace, sim, estimate(estimator, sim))
    return trace


def integral(t: np.ndarray, x: np.ndarray) -> np.ndarray:
    """Running trapezoidal integral of x(t)."""
    return np.concatenate([[0.0], np.cumsum(0.5 * (x[1:] + x[:-1]) * np.diff(t))])


def metrics(trace: Trace) -> dict:
    """Peak slip velocity true vs estimated, their timing, and the integrated angle error."""
    t, w, w_hat = trace["t"], trace["omega"], trace["omega_hat"]
    i, j = int(np.argmax(np.abs(w))), int(np.argmax(np.abs(w_hat)))
    theta, theta_hat = integral(t, w), integral(t, w_hat)
    after = np.nonzero((t > t[i]) & (np.abs(w) < 0.05 * abs(w[i])))[0]
    k = int(after[0]) if after.size else len(t) - 1  # the slip is over here
    return {
        "t_slip_over": float(t[k]),
        "theta_error_after_slip": float(theta_hat[k] - theta[k]),
        "theta_after_slip": float(theta[k]),
        "peak_omega": float(w[i]),
        "peak_omega_hat": float(w_hat[j]),
        "peak_ratio": float(w_hat[j] / w[i]) if w[i] else math.nan,
        "t_peak_omega": float(t[i]),
        "t_peak_omega_hat": float(t[j]),
        "final_theta": float(theta[-1]),
        "final_theta_hat": float(theta_hat[-1]),
        "max_theta_error": float(np.max(np.abs(theta - theta_hat))),
        "rms_omega_error": float(np.sqrt(np.mean((w - w_hat) ** 2))),
        "dropped": bool(np.any(trace["held"] == 0.0)),
    }


def plot(trace: Trace, path: Path) -> None:
    """Figure 3.5: velocities, angles, f_n with tau_n, g against y."""
    t = trace["t"]
    fig, ax = plt.subplots(4, 1, figsize=(8, 10), sharex=True)
    ax[0].plot(t, trace["omega"], label="omega (true)")
    ax[0].plot(t, trace["omega_hat"], "--", label="omega_hat")
    ax[0].plot(t, np.abs(trace["omega"] - trace["omega_hat"]), ":", label="|error|")
    ax[0].set_ylabel("[rad/s]")
    ax[1].plot(t, integral(t, trace["omega"]), label="theta")
    ax[1].plot(t, integral(t, trace["omega_hat"]), "--", label="theta_hat")
    ax[1].set_ylabel("[rad]")
    ax[2].plot(t, trace["f_n"], label="f_n")
    ax[2].set_ylabel("[N]")
    ax2 = ax[2].twinx()
    ax2.plot(t, trace["tau_n"], "r", label="tau_n")
    ax2.set_ylabel("[N m]")
    ax[3].plot(t, np.abs(trace["g"]), label="g")
    ax[3].plot(t, np.abs(trace["y"]), "--", label="|y|")
    ax[3].set_ylabel("[N m]")
    ax[3].set_xlabel("t [s]")
    save_figure(fig, ax, path)


def save_figure(fig, axes, path: Path) -> None:
    """Legends and grids on every axis, then the PNG; the figure is closed."""
    for a in axes:
        a.legend(loc="upper right")
        a.grid(True)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def write(out: Path, name: str, result: dict, trace: Trace, plotter) -> None:
    """metrics.json and the figure into `out`, and the metrics on the terminal."""
    out.mkdir(parents=True, exist_ok=True)
    (out / "metrics.json").write_text(strict_json.dumps(result, indent=2))
    plotter(trace, out / f"{name}.png")
    print(strict_json.dumps(result, indent=2))


def experiment_args(
    doc: str, gravity_torque: float, torque_help: str = "[N m]"
) -> argparse.Namespace:
    """--out, --seed, --gravity-torque and --params, shared by the chapter 3 experiments."""
    parser = argparse.ArgumentParser(description=doc.splitlines()[0])
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--gravity-torque", type=float, default=gravity_torque, help=torque_help)
    parser.add_argument(
        "--params",
        choices=("calibrated", "copied"),
        default="calibrated",
        help="the controller's mu, beta_A: by the rub of appendix B.2 on the plant (default), "
        "or copied from the plant's truth",
    )
    return parser.parse_args()


def experiment_bench(args: argparse.Namespace) -> Bench:
    """The plant and the controller's parameters of a chapter 3 experiment's arguments."""
    source: Source = args.params
    return make_bench(args.gravity_torque, source, args.seed)


def main() -> None:
    args = experiment_args(__doc__, 0.045)
    setup = experiment_bench(args)
    trace = run(setup, args.seed)
    result = {**metrics(trace), **plant_report(setup)}
    write(args.out, "observer_experiment", result, trace, plot)


if __name__ == "__main__":
    main()
