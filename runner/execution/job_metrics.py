"""Metrics of one executed job: forces, slip, pivot angle errors (from the trace and the stages)."""

from __future__ import annotations

import numpy as np

from runner.execution.execution_trace import ExecutionTrace


def _peak(values: np.ndarray) -> float | None:
    return float(np.max(np.abs(values))) if len(values) else None


def grasp_metrics(trace: ExecutionTrace) -> dict:
    """Peak and mean commanded force [N], peak |ω̂| [rad/s], peak f_t [N], |τ_n| [N m].

    ω̂ is the slip observer's estimate (3.32), not a measured slip: hence `max_estimated_slip_rate`.
    The backend's events carry no in-hand angle, and the runner does not read the simulator's.
    """
    _, f_n = trace.signal("f_n")
    return {
        "max_f_n": _peak(f_n),
        "mean_f_n": float(np.mean(f_n)) if len(f_n) else None,
        "max_estimated_slip_rate": _peak(trace.signal("omega_hat")[1]),
        "max_f_t": _peak(trace.signal("f_t")[1]),
        "max_tau_n": _peak(trace.signal("tau_n")[1]),
        "max_tracking_error": tracking_error(trace),
    }


def tracking_error(trace: ExecutionTrace) -> float | None:
    """Largest |q_measured − q_commanded| over the job [rad]."""
    if not trace.t:
        return None
    return float(np.max(np.abs(np.asarray(trace.q_meas) - np.asarray(trace.q_cmd))))


def job_metrics(trace: ExecutionTrace, stage_metrics: dict) -> dict:
    """Everything report.json lists for a job."""
    out = grasp_metrics(trace)
    pivots = stage_metrics.get("pivot", [])
    out["pivots"] = pivots
    out["max_pivot_angle_error"] = max((p["angle_error"] for p in pivots), default=None)
    out["object_pose_correction"] = stage_metrics.get(
        "object_pose_correction", []
    )  # [m], from servoing
    out["after_servo"] = stage_metrics.get("after_servo", [])  # the local re-plan's summary
    out["stages"] = stage_metrics.get("stages", {})
    return out
