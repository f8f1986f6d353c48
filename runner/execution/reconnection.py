"""Exponential reconnection of the commanded trajectory onto a planned one, eq. (4.9).

(4.9) reads q(t) = (q_l − q̂(t)) e^(−α(t−t0)) + q̂(t): continuous in position at t0, but its
velocity jumps by −α (q_l − q̂(t0)) + q̂'(t0) − q'_l. The thesis states (4.4.1) that the
connection keeps position, velocity and acceleration continuous, so we take the offset
δ(τ) = q(t0+τ) − q̂(t0+τ) as (a + b τ + c τ²) e^(−ατ) with a, b, c matching the offset's
value, rate and curvature at τ = 0; with matching velocity and acceleration (b = αa,
c = α²a/2) it decays at the same rate α, and with b = c = 0 it is (4.9) itself.

A TOPPRA plan starts from rest with a step to full acceleration. Matching the command's
acceleration to the plan's first sample would make δ'' cancel that step, and δ would grow
(≈ −q̂''(0) τ²/2) to a tenth of a radian off the planned corridor. The step is the plan's own
(executing R1 or R5 as planned has it too), so ExponentialReconnection matches the command's
velocity and the plan's acceleration: the connection adds no discontinuity of its own.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from runner.execution.joint_reference import CommandState


class OffsetCoefficients(NamedTuple):
    """a, b, c of δ(τ) = (a + b τ + c τ²) e^(−ατ); shapes (n,) [rad, rad/s, rad/s^2]."""

    a: np.ndarray
    b: np.ndarray
    c: np.ndarray


def offset_coefficients(
    start: CommandState, planned: CommandState, alpha: float
) -> OffsetCoefficients:
    """Coefficients making q = q̂ + δ continuous in q, q', q'' at t0 [α in 1/s]."""
    a = start.q - planned.q
    b = (start.qd - planned.qd) + alpha * a
    c = 0.5 * ((start.qdd - planned.qdd) + 2.0 * alpha * b - alpha * alpha * a)
    return OffsetCoefficients(a, b, c)


def offset(coefficients: OffsetCoefficients, alpha: float, tau: float) -> CommandState:
    """δ(τ), δ'(τ), δ''(τ) at τ = t − t0 >= 0 [s]."""
    a, b, c = coefficients
    e = np.exp(-alpha * tau)
    p = a + b * tau + c * tau * tau
    dp = b + 2.0 * c * tau
    return CommandState(
        p * e, (dp - alpha * p) * e, (2.0 * c - 2.0 * alpha * dp + alpha * alpha * p) * e
    )


class ExponentialReconnection:
    """q(t) = q̂(t) + δ(t − t0), eq. (4.9) made C2 (see the module docstring)."""

    def __init__(self, start: CommandState, planned_start: CommandState, alpha: float) -> None:
        self.alpha = float(alpha)
        own_step = planned_start._replace(qdd=start.qdd)  # see the module docstring
        self.coefficients = offset_coefficients(start, own_step, self.alpha)

    def __call__(self, planned: CommandState, tau: float) -> CommandState:
        """Commanded state at τ [s] given the planned state q̂(t0 + τ)."""
        d = offset(self.coefficients, self.alpha, tau)
        return CommandState(planned.q + d.q, planned.qd + d.qd, planned.qdd + d.qdd)

    def residual(self, tau: float) -> float:
        """Largest |δ_i(τ)| [rad]: how far the command still is from the plan."""
        return float(np.max(np.abs(offset(self.coefficients, self.alpha, tau).q)))
