"""Velocity-control experiment of thesis section 3.7.1 (table 3.2, figure 3.10) on the embedded simulator.

The block of section 3.4.1 is gripped so that gravity makes about 0.015 N m; the grasp
force f_n = f_bar + C_omega(omega_d - omega_hat) (3.61) with the gains of table 3.2 lets it
pivot along a trapezoidal slip-velocity reference omega_d, f_bar being re-latched to
k_s f_nLS whenever omega_d is zero.

    python examples/velocity_control_experiment.py --out runs/velocity_control
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from calibrated_bench import Bench, plant_report  # noqa: E402
from observer_experiment import (  # noqa: E402
    SAMPLE,
    Trace,
    bench,
    estimate,
    estimator_for,
    experiment_args,
    experiment_bench,
    integral,
    record,
    save_figure,
    warm_up,
    write,
)

from skills.contact.velocity_controller import VelocityController  # noqa: E402

# Trapezoid: still until T0, ramp to OMEGA_PEAK in T_RAMP, hold T_HOLD, ramp back to 0 [s, rad/s].
T0, T_RAMP, T_HOLD, OMEGA_PEAK = 2.0, 1.0, 2.0, -0.3


def omega_d(t: float) -> float:
    """Trapezoidal reference [rad/s]; negative: the way gravity turns the block (s_u = -1)."""
    ramp = (t - T0) / T_RAMP
    down = (t - T0 - T_RAMP - T_HOLD) / T_RAMP
    return OMEGA_PEAK * float(np.clip(min(ramp, 1.0 - down), 0.0, 1.0))


def run(setup: Bench, seed: int, duration: float = 10.0) -> Trace:
    """The experiment on the bench, starting from a firm 6 N grasp."""
    sim = bench(setup, 6.0, seed)
    estimator = estimator_for(setup)
    warm_up(estimator, sim)
    controller = VelocityController(s_u=-1.0)
    trace = Trace(start=sim.time)
    while sim.time - trace.start < duration:
        sim.advance(SAMPLE)
        est = estimate(estimator, sim)
        reference = omega_d(sim.time - trace.start)
        command = controller.step(SAMPLE, reference, est)
        sim.command_grasp_force(command.f_n)
        record(trace, sim, est, omega_d=reference, f_cmd=command.f_n, f_bar=command.f_bar)
    return trace


def metrics(trace: Trace) -> dict:
    """Tracking of the trapezoid by the true slip velocity (the IMU's role) and by the estimate."""
    t, w, w_hat, w_d = trace["t"], trace["omega"], trace["omega_hat"], trace["omega_d"]
    plateau = (t > T0 + T_RAMP + 0.5) & (t < T0 + T_RAMP + T_HOLD)
    moving = (t > T0) & (t < T0 + 2 * T_RAMP + T_HOLD)
    theta, theta_d = integral(t, w), integral(t, w_d)
    return {
        "omega_peak_reference": OMEGA_PEAK,
        "plateau_mean_omega": float(w[plateau].mean()),
        "plateau_mean_omega_hat": float(w_hat[plateau].mean()),
        "plateau_rms_error": float(np.sqrt(np.mean((w - w_d)[plateau] ** 2))),
        "rms_error_while_moving": float(np.sqrt(np.mean((w - w_d)[moving] ** 2))),
        "max_theta_error_while_moving": float(np.max(np.abs(theta - theta_d)[moving])),
        "final_theta": float(theta[-1]),
        "final_theta_d": float(theta_d[-1]),
        "final_theta_hat": float(integral(t, w_hat)[-1]),
        "dropped": bool(np.any(trace["held"] == 0.0)),
    }


def plot(trace: Trace, path: Path) -> None:
    """Figure 3.10: velocities, angles, f_n with tau_n, g against y."""
    t = trace["t"]
    fig, ax = plt.subplots(4, 1, figsize=(8, 10), sharex=True)
    ax[0].plot(t, trace["omega_d"], "k", label="omega_d")
    ax[0].plot(t, trace["omega"], label="omega (true)")
    ax[0].plot(t, trace["omega_hat"], "--", lw=0.8, label="omega_hat")
    ax[0].set_ylabel("[rad/s]")
    for key, label in (("omega_d", "theta_d"), ("omega", "theta"), ("omega_hat", "theta_hat")):
        ax[1].plot(t, integral(t, trace[key]), label=label)
    ax[1].set_ylabel("[rad]")
    ax[2].plot(t, trace["f_cmd"], label="f_n command")
    ax[2].plot(t, trace["f_n"], label="f_n actual")
    ax[2].plot(t, trace["f_bar"], ":", label="f_bar")
    ax[2].set_ylabel("[N]")
    right = ax[2].twinx()
    right.plot(t, trace["tau_n"], "r", lw=0.8, label="tau_n")
    right.set_ylabel("[N m]")
    ax[3].plot(t, np.abs(trace["g"]), label="g")
    ax[3].plot(t, np.abs(trace["y"]), "--", label="|y|")
    ax[3].set_ylim(
        0.0, 1.5 * np.percentile(np.abs(trace["g"]), 99)
    )  # past the first sample's transient
    ax[3].set_ylabel("[N m]")
    ax[3].set_xlabel("t [s]")
    save_figure(fig, ax, path)


def main() -> None:
    args = experiment_args(__doc__, 0.015)
    setup = experiment_bench(args)
    trace = run(setup, args.seed)
    result = {**metrics(trace), **plant_report(setup)}
    write(args.out, "velocity_control_experiment", result, trace, plot)


if __name__ == "__main__":
    main()
