"""Dense re-check of a timed path: collisions between samples, joint position and speed limits."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from runner.planning.exceptions import PathCheckError

# Interpolated samples of a checked path are at most this far apart in any joint [rad].
CHECK_STEP = 0.01
SPEED_TOLERANCE = 1.02
POSITION_TOLERANCE = 1e-6  # [rad]


def dense_samples(
    t: np.ndarray, q: np.ndarray, step: float = CHECK_STEP
) -> tuple[np.ndarray, np.ndarray]:
    """Linear resampling of (t, q [n, k]) so that no joint moves more than step [rad] between samples."""
    ts, qs = [t[:1]], [q[:1]]
    for i in range(len(t) - 1):
        n = max(int(np.ceil(np.max(np.abs(q[i + 1] - q[i])) / step)), 1)
        a = np.arange(1, n + 1)[:, None] / n
        ts.append(t[i] + (t[i + 1] - t[i]) * a[:, 0])
        qs.append(q[i] + (q[i + 1] - q[i]) * a)
    return np.concatenate(ts), np.concatenate(qs)


def check_timed_path(
    t: np.ndarray,
    q: np.ndarray,
    qd: np.ndarray,
    lower: np.ndarray,
    upper: np.ndarray,
    v_max: np.ndarray,
    valid: Callable[[np.ndarray], bool],
    step: float = CHECK_STEP,
) -> None:
    """Raise PathCheckError at the first sample out of limits or in collision."""
    over = np.maximum(lower - q, q - upper).max(axis=1)
    for i in np.flatnonzero(over > POSITION_TOLERANCE)[:1]:
        raise PathCheckError(float(t[i]), f"joint position limit (exceeded by {over[i]:.2g} rad)")
    for i in np.flatnonzero(np.any(np.abs(qd) > v_max * SPEED_TOLERANCE, axis=1))[:1]:
        raise PathCheckError(float(t[i]), "joint speed limit")
    ts, qs = dense_samples(t, q, step)
    for ti, qi in zip(ts, qs):
        if not valid(qi):
            raise PathCheckError(float(ti), "collision or path constraint violated")
