"""Slipping-avoidance experiment of thesis section 3.5.1 (figure 3.7) on the embedded simulator.

The block of section 3.4.1 is held off its centre of mass while a support carries most of
its weight, so the control law (3.50) starts from a low grasp force. The support is then
removed within 10 ms. The run is made twice from the same seed: with the full controller
k_s f_nLS + |C_d omega_hat| (k_d 10, p_d 7, z_d 250) and with the static contribution
k_s f_nLS alone; the object's rotation after the release is compared.

    python examples/slipping_avoidance_experiment.py --out runs/slipping_avoidance
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from calibrated_bench import Bench, carry, plant_report  # noqa: E402
from observer_experiment import (  # noqa: E402
    SAMPLE,
    Trace,
    bench,
    estimate,
    estimator_for,
    experiment_args,
    experiment_bench,
    record,
    save_figure,
    warm_up,
    write,
)

from skills.contact.slipping_avoidance_controller import (
    SlippingAvoidanceConfig,  # noqa: E402
    SlippingAvoidanceController,
)

RELEASE_AT = 1.0  # [s]
RELEASE_TIME = 0.01  # the support disappears within [s]
SUPPORTED = 0.7  # share of the weight the support carries before the release [-]


def support_share(t: float) -> float:
    """Share [-] of the weight the support carries at t [s]: SUPPORTED, removed linearly from
    RELEASE_AT."""
    return SUPPORTED * min(1.0, max(0.0, 1.0 - (t - RELEASE_AT) / RELEASE_TIME))


def run(dynamic: bool, setup: Bench, seed: int, duration: float = 3.0) -> Trace:
    """One run of the experiment; dynamic=False keeps only k_s f_nLS (k_d = 0)."""
    mass = setup.truth.mass
    config = SlippingAvoidanceConfig() if dynamic else SlippingAvoidanceConfig(k_d=0.0)
    controller = SlippingAvoidanceController(config)
    estimator = estimator_for(setup)
    sim = bench(setup, 4.0, seed, carried=SUPPORTED)
    warm_up(estimator, sim)
    trace = Trace(start=sim.time)
    while sim.time - trace.start < duration:
        carry(sim, mass, support_share(sim.time - trace.start))
        sim.advance(SAMPLE)
        est = estimate(estimator, sim)
        command = controller.step(SAMPLE, est)
        sim.command_grasp_force(command.f_n)
        record(
            trace,
            sim,
            est,
            f_cmd=command.f_n,
            f_static=command.f_static,
            f_dynamic=command.f_dynamic,
        )
    return trace


def rotation_after_release(trace: Trace) -> float:
    """Largest |theta - theta(release)| after the release [rad]."""
    t, theta = trace["t"], trace["theta"]
    at_release = theta[np.searchsorted(t, RELEASE_AT)]
    return float(np.max(np.abs(theta[t >= RELEASE_AT] - at_release)))


def metrics(full: Trace, static: Trace) -> dict:
    """Rotation with the full law vs the static contribution only, and the forces involved."""
    rot_full, rot_static = rotation_after_release(full), rotation_after_release(static)
    after = full["t"] >= RELEASE_AT
    return {
        "rotation_full": rot_full,
        "rotation_static_only": rot_static,
        "ratio_static_over_full": rot_static / rot_full if rot_full > 0 else float("inf"),
        "f_n_before_release": float(full["f_n"][~after][-1]),
        "f_n_max_full": float(full["f_n"].max()),
        "f_n_max_static_only": float(static["f_n"].max()),
        "peak_omega_full": float(np.abs(full["omega"]).max()),
        "peak_omega_static_only": float(np.abs(static["omega"]).max()),
        "dropped": bool(np.any(full["held"] == 0.0) or np.any(static["held"] == 0.0)),
    }


def plot(traces: dict[str, Trace], path: Path) -> None:
    """Figure 3.7: static/dynamic action and omega_hat; commanded vs actual f_n; tau_n; theta."""
    fig, ax = plt.subplots(4, 1, figsize=(8, 10), sharex=True)
    full = traces["full"]
    t = full["t"]
    ax[0].plot(t, full["f_static"], "g", label="static k_s f_nLS")
    ax[0].plot(t, full["f_dynamic"], "m", label="dynamic |C_d omega_hat|")
    ax[0].set_ylabel("[N]")
    right = ax[0].twinx()
    right.plot(t, full["omega_hat"], "r", lw=0.8, label="omega_hat")
    right.set_ylabel("[rad/s]")
    ax[1].plot(t, full["f_cmd"], label="f_n computed")
    ax[1].plot(t, full["f_n"], label="f_n actual")
    ax[1].set_ylabel("[N]")
    ax[2].plot(t, full["tau_n"], label="tau_n measured")
    ax[2].set_ylabel("[N m]")
    for name, trace in traces.items():
        ax[3].plot(trace["t"], trace["theta"], label=f"theta ({name})")
    ax[3].set_ylabel("[rad]")
    ax[3].set_xlabel("t [s]")
    for a in ax:
        a.axvline(RELEASE_AT, color="k", lw=0.5)
    save_figure(fig, ax, path)


def main() -> None:
    args = experiment_args(__doc__, 0.045, "[N m] without the support")
    setup = experiment_bench(args)
    traces = {
        "full": run(True, setup, args.seed),
        "static only": run(False, setup, args.seed),
    }
    result = {**metrics(traces["full"], traces["static only"]), **plant_report(setup)}
    write(args.out, "slipping_avoidance_experiment", result, traces, plot)


if __name__ == "__main__":
    main()
