"""Time-optimal path parametrisation with TOPPRA under joint velocity and acceleration limits."""

from __future__ import annotations

import logging
from typing import NamedTuple

import numpy as np
import toppra as ta
import toppra.algorithm as algo
import toppra.constraint as constraint

from runner.planning.exceptions import PlanningError

logging.getLogger("toppra").setLevel(logging.WARNING)


class TimedPath(NamedTuple):
    """Samples of a timed joint path: t (n,) [s], q (n, k) [rad], qd (n, k) [rad/s]."""

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray

    @property
    def duration(self) -> float:
        """Total time [s]."""
        return float(self.t[-1])


class TimingError(PlanningError):
    """TOPPRA found no parametrisation (should not happen for a geometric path at rest)."""

    reason = "timing_failed"


def densify(path: np.ndarray, step: float) -> np.ndarray:
    """Polyline waypoints [n, k] resampled so no joint moves more than step [rad] between points."""
    out = [path[0]]
    for a, b in zip(path[:-1], path[1:]):
        n = max(int(np.ceil(np.max(np.abs(b - a)) / step)), 1)
        out += [a + (b - a) * k / n for k in range(1, n + 1)]
    return np.array(out)


def _unique(path: np.ndarray) -> np.ndarray:
    """Drop repeated consecutive waypoints (TOPPRA needs a strictly increasing path parameter)."""
    keep = np.r_[True, np.linalg.norm(np.diff(path, axis=0), axis=1) > 1e-9]
    return path[keep]


def static_path(q: np.ndarray, duration: float, dt: float) -> TimedPath:
    """Standing still at q (k,) for duration [s]."""
    t = np.arange(0.0, duration + dt / 2, dt) if duration > 0 else np.zeros(1)
    return TimedPath(t, np.tile(q, (len(t), 1)), np.zeros((len(t), len(q))))


def time_path(
    path: np.ndarray,
    v_max: np.ndarray,
    a_max: np.ndarray,
    dt: float = 0.01,
    waypoint_step: float = 0.05,
    bounds: tuple[np.ndarray, np.ndarray] | None = None,
) -> TimedPath:
    """TOPPRA timing of a joint path [n, k] starting and ending at rest, sampled every dt [s].

    bounds (lower, upper) (k,) [rad]: the cubic spline through waypoints at a joint limit can
    overshoot it by micro-radians; samples are clipped back into the bounds.
    """
    path = _unique(densify(np.asarray(path, float), waypoint_step))
    if len(path) < 2:
        return static_path(path[0], 0.0, dt)
    s = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(path, axis=0), axis=1))]
    spline = ta.SplineInterpolator(s / s[-1], path)
    constraints = [
        constraint.JointVelocityConstraint(np.asarray(v_max, float)),
        constraint.JointAccelerationConstraint(np.asarray(a_max, float)),
    ]
    # gridpoints=None lets TOPPRA place its grid by path curvature: limits hold between grid points too.
    instance = algo.TOPPRA(
        constraints, spline, gridpoints=None, parametrizer="ParametrizeConstAccel"
    )
    trajectory = instance.compute_trajectory(0.0, 0.0)
    if trajectory is None:
        raise TimingError(f"TOPPRA failed on a path of {len(path)} waypoints")
    t = np.r_[np.arange(0.0, trajectory.duration, dt), trajectory.duration]
    q = trajectory(t) if bounds is None else np.clip(trajectory(t), *bounds)
    return TimedPath(t, q, trajectory(t, 1))
