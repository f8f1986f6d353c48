"""Tabulated inverse of the sigma-curve map ln|c~| -> ln|sigma| (2.53), the CoR solver's first guess.

ln|sigma| is monotone in ln|c~| and close to linear (slope gamma+1 near c~ = 0, 1 far away),
so a cubic spline of ln|c~| on a uniform ln|sigma| grid is accurate to ~1e-8; the solver's
Newton iteration then only has to confirm the guess (one evaluation) instead of searching.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.interpolate import PchipInterpolator

from skills.contact.limit_surface import LimitSurface
from skills.contact.limit_surface_table import local_cubic_coefficients

_LOG_A_LOW = math.log(1e-6)  # below: the small-c~ asymptote |sigma| ~ (alpha |c~|)^(gamma+1)
_DENSE = 40000
_INTERVALS = 8192


class SigmaInverseTable:
    """ln|c~| as a function of ln|sigma| on [ln|sigma|(1e-6), ln|sigma|(c~_max)] for one (k, gamma)."""

    def __init__(self, ls: LimitSurface, gamma: float, c_tilde_max: float) -> None:
        self.gamma = gamma
        log_a = np.linspace(_LOG_A_LOW, math.log(c_tilde_max), _DENSE)
        a = np.exp(log_a)
        log_sigma = (gamma + 1.0) * np.log(np.abs(ls.ft_star(a))) - np.log(ls.tau_star(a))
        self.s_low, self.s_high = float(log_sigma[0]), float(log_sigma[-1])
        grid = np.linspace(self.s_low, self.s_high, _INTERVALS + 1)
        self._scale = _INTERVALS / (self.s_high - self.s_low)
        self._coefficients = local_cubic_coefficients(
            grid, PchipInterpolator(log_sigma, log_a)(grid)
        )

    def log_c(self, log_sigma: float) -> float:
        """First guess of ln|c~| for ln|sigma| [-]; asymptotic below the table, clamped above."""
        if log_sigma <= self.s_low:
            return _LOG_A_LOW + (log_sigma - self.s_low) / (self.gamma + 1.0)
        x = min((log_sigma - self.s_low) * self._scale, float(_INTERVALS))
        i = min(int(x), _INTERVALS - 1)
        t = x - i
        c0, c1, c2, c3 = self._coefficients[i]
        return ((c3 * t + c2) * t + c1) * t + c0
