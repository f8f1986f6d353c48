"""The limits every command to a cell is checked against before it is sent (LimitError).

Shared by the ros2 backend (before anything goes out on DDS) and the replay backend (which
refuses what a cell would). Units: rad, N, m/s.
"""

from __future__ import annotations

import numpy as np

from runner.backends.ros2.exceptions import LimitError

GRIPPER_MAX_SPEED = 0.4  # the WSG-50's finger speed limit [m/s]
# [rad] a set-point this far past a joint limit is a rounding (a timed path that ends on the
# limit): clipped onto it, as the simulated arm clips; farther is refused.
LIMIT_TOLERANCE = 1e-3
# [N] a force this far past its limit is a rounding (the release ramp starts at the held force,
# 10.00000000000001 N when that is the 10 N limit): clipped onto it, as the simulated gripper
# clips; farther is refused.
FORCE_TOLERANCE = 1e-6


def arm_set_point(q: np.ndarray, limits: tuple[np.ndarray, np.ndarray]) -> np.ndarray:
    """q [rad] (n,) within the joint limits (lower, upper), a rounding clipped onto them."""
    q = np.asarray(q, dtype=float)
    lower, upper = limits
    if q.shape != lower.shape or not np.all(np.isfinite(q)):
        raise LimitError("arm set-point shape/finiteness", q.tolist(), lower.shape)
    if np.any(q < lower - LIMIT_TOLERANCE) or np.any(q > upper + LIMIT_TOLERANCE):
        raise LimitError("arm set-point", q.tolist(), [lower.tolist(), upper.tolist()])
    return np.minimum(np.maximum(q, lower), upper)


def step(q: np.ndarray, measured: np.ndarray, max_step: float) -> None:
    """Refuse a set-point q [rad] more than `max_step` [rad] from the measured position."""
    largest = float(np.max(np.abs(np.asarray(q) - measured)))
    if largest > max_step:
        raise LimitError("arm set-point step [rad]", round(largest, 4), max_step)


def grasp_force(f_n: float, max_force: float) -> float:
    """A grasp force set-point f_n [N] within 0..max_force [N], a rounding clipped onto them."""
    tolerance = FORCE_TOLERANCE
    if not np.isfinite(f_n) or not -tolerance <= f_n <= max_force + tolerance:
        raise LimitError("grasp force [N]", f_n, [0.0, max_force])
    return float(min(max(f_n, 0.0), max_force))


def finger_speed(velocity: float) -> float:
    """A finger opening rate [m/s] within the WSG-50's speed limit."""
    if not np.isfinite(velocity) or abs(velocity) > GRIPPER_MAX_SPEED:
        raise LimitError("finger speed [m/s]", velocity, GRIPPER_MAX_SPEED)
    return float(velocity)
