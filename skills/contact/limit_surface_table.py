"""Fast tabulated f~*_tLS, tau~*_nLS: cubic splines on the compact variable u = |c~|/(1+|c~|).

The map u sends [0, inf] to [0, 1]: the whole axis, including the translational limit,
fits one uniform grid, so a lookup is one multiply and an int() (no bisection), and both
functions are smooth in u near u = 1 (f~* + 1 ~ 1/c~^2, tau~* ~ 1/c~). The knot at u = 1/2
sits on |c~| = 1, the patch edge where the functions are least smooth.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from scipy.interpolate import CubicSpline

from skills.contact.limit_surface_reference import ft_star_reference, tau_star_reference

DEFAULT_INTERVALS = 2048  # max abs error ~1e-7 for k in [2, inf] (see bench, metrics.json)


class StarValues(NamedTuple):
    """f~*, tau~* at |c~| and their slopes d/d|c~| (f~* here is for c~ >= 0, i.e. <= 0)."""

    ft: float
    tau: float
    dft: float
    dtau: float


def local_cubic_coefficients(
    u: np.ndarray, y: np.ndarray
) -> list[tuple[float, float, float, float]]:
    """Per-interval (c0, c1, c2, c3) of p(t) = c0 + c1 t + c2 t^2 + c3 t^3, t in [0, 1]."""
    spline = CubicSpline(u, y, bc_type="not-a-knot")
    h = u[1] - u[0]
    c3, c2, c1, c0 = spline.c
    return list(zip(c0.tolist(), (c1 * h).tolist(), (c2 * h**2).tolist(), (c3 * h**3).tolist()))


class LimitSurfaceTable:
    """Cubic-spline table of the NLS functions for one k, built once from the reference."""

    def __init__(self, k: float, intervals: int = DEFAULT_INTERVALS) -> None:
        self.k = k
        self.intervals = intervals
        u = np.linspace(0.0, 1.0, intervals + 1)
        with np.errstate(divide="ignore"):
            a = np.where(u < 1.0, u / np.maximum(1.0 - u, 0.0), np.inf)
        ft, tau = ft_star_reference(a, k), tau_star_reference(a, k)
        ft[0], tau[0] = (
            0.0,
            1.0,
        )  # exact at c~ = 0: keeps |f~*| > 0 and relative accuracy as c~ -> 0
        self._ft = local_cubic_coefficients(u, ft)
        self._tau = local_cubic_coefficients(u, tau)
        self._ft_array = np.array(self._ft).T  # (4, intervals)
        self._tau_array = np.array(self._tau).T  # (4, intervals)
        # values' last argument and answer: a pure function of a, asked for the same |c~| by the
        # CoR solver, g (3.15) and f_nLS (3.47)-(3.48) within one estimation step.
        self._last_values: tuple[float, tuple[float, float]] = (math.nan, (math.nan, math.nan))

    def _locate(self, a: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        with np.errstate(invalid="ignore"):
            u = np.where(np.isinf(a), 1.0, a / (1.0 + a))
        x = u * self.intervals
        i = np.minimum(x.astype(np.intp), self.intervals - 1)
        return i, x - i

    @staticmethod
    def _horner(coeffs: np.ndarray, i: np.ndarray, t: np.ndarray) -> np.ndarray:
        c = coeffs[:, i]  # (4, n)
        return ((c[3] * t + c[2]) * t + c[1]) * t + c[0]

    def ft_star(self, c_tilde: np.ndarray) -> np.ndarray:
        """Fast f~*_tLS(c~) [-], vectorised, odd in c~ (2.41)."""
        c = np.asarray(c_tilde, dtype=float)
        i, t = self._locate(np.abs(c))
        return -np.sign(c) * np.abs(self._horner(self._ft_array, i, t))

    def tau_star(self, c_tilde: np.ndarray) -> np.ndarray:
        """Fast tau~*_nLS(c~) [-], vectorised, even and positive (2.42)."""
        c = np.asarray(c_tilde, dtype=float)
        i, t = self._locate(np.abs(c))
        return self._horner(self._tau_array, i, t)

    def _cell(self, a: float) -> tuple[int, float]:
        """Interval index and local coordinate t in [0, 1] of a = |c~| on the u grid."""
        n = self.intervals
        x = (a / (1.0 + a) if a < 1e300 else 1.0) * n
        i = int(x)
        if i >= n:
            i = n - 1
        return i, x - i

    def values(self, a: float) -> tuple[float, float]:
        """Scalar (f~*(a), tau~*(a)) for a = |c~| >= 0, without slopes (cheaper than star)."""
        last, answer = self._last_values
        if a == last:
            return answer
        i, t = self._cell(a)
        f0, f1, f2, f3 = self._ft[i]
        g0, g1, g2, g3 = self._tau[i]
        answer = ((f3 * t + f2) * t + f1) * t + f0, ((g3 * t + g2) * t + g1) * t + g0
        self._last_values = (a, answer)
        return answer

    def star(self, a: float) -> StarValues:
        """Scalar f~*(a), tau~*(a) and slopes for a = |c~| >= 0, pure-float path for 1 kHz loops."""
        i, t = self._cell(a)
        f0, f1, f2, f3 = self._ft[i]
        g0, g1, g2, g3 = self._tau[i]
        # dt/da = n du/da = n / (1 + a)^2
        dt_da = self.intervals / ((1.0 + a) * (1.0 + a)) if a < 1e150 else 0.0
        return StarValues(
            ((f3 * t + f2) * t + f1) * t + f0,
            ((g3 * t + g2) * t + g1) * t + g0,
            ((3.0 * f3 * t + 2.0 * f2) * t + f1) * dt_da,
            ((3.0 * g3 * t + 2.0 * g2) * t + g1) * dt_da,
        )
