"""Bracketed Newton iteration on scalars (Newton step, bisection whenever it would leave the bracket).

Hand-written rather than scipy.optimize.root_scalar: the CoR is solved on every 500-2000 Hz
sensor sample and root_scalar's per-call overhead alone exceeds the whole step budget.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import NamedTuple


class Root(NamedTuple):
    """Result of a bracketed solve: x, iterations used, whether |step| fell below tol."""

    x: float
    iterations: int
    converged: bool


def safeguarded_newton(
    fun: Callable[[float], tuple[float, float]],
    lo: float,
    hi: float,
    x0: float,
    tol: float,
    max_iterations: int,
) -> Root:
    """Root of an increasing-through-zero fun on [lo, hi] with fun(lo) <= 0 <= fun(hi).

    fun returns (value, derivative). Never leaves the bracket, so it cannot diverge; it
    falls back to bisection, which halves the bracket, when Newton misbehaves.
    """
    x = min(max(x0, lo), hi)
    for iteration in range(1, max_iterations + 1):
        value, slope = fun(x)
        if value > 0.0:
            hi = x
        elif value < 0.0:
            lo = x
        else:
            return Root(x, iteration, True)
        step = value / slope if slope > 0.0 else float("inf")
        x_new = x - step
        if not (lo < x_new < hi):
            x_new = 0.5 * (lo + hi)
        if abs(x_new - x) < tol or hi - lo < tol:
            return Root(x_new, iteration, True)
        x = x_new
    return Root(x, max_iterations, False)
