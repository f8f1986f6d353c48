"""The normalized Limit Surface of one pressure shape k, eqs. (2.33)-(2.44)."""

from __future__ import annotations

import numpy as np

from skills.contact.limit_surface_reference import ft_star_reference, tau_star_reference
from skills.contact.limit_surface_table import DEFAULT_INTERVALS, LimitSurfaceTable, StarValues
from skills.contact.pressure import check_shape_k, xi, xi_nu


class LimitSurface:
    """NLS functions f~*_tLS(c~), tau~*_nLS(c~) for shape k, fast (table) and reference.

    The table is built once, at construction (about 0.2 s), and owned by this object:
    share one instance per k rather than rebuilding.
    """

    def __init__(self, k: float, intervals: int = DEFAULT_INTERVALS) -> None:
        check_shape_k(k)
        self.k = float(k)
        self.xi = xi(k)
        self.xi_nu = xi_nu(k)
        self._table = LimitSurfaceTable(self.k, intervals)
        # Bound directly: these run ~10 times per control sample.
        self.star = self._table.star
        self.values = self._table.values

    def ft_star(self, c_tilde: np.ndarray) -> np.ndarray:
        """f~*_tLS(c~) [-], eq. (2.35) via the table; sign(f~*) = -sign(c~), eq. (2.41)."""
        return self._table.ft_star(c_tilde)

    def tau_star(self, c_tilde: np.ndarray) -> np.ndarray:
        """tau~*_nLS(c~) [-], eq. (2.36) via the table; always > 0, eq. (2.42)."""
        return self._table.tau_star(c_tilde)

    def ft_star_reference(self, c_tilde: np.ndarray) -> np.ndarray:
        """f~*_tLS(c~) [-] by numerical integration of eq. (2.35)."""
        return ft_star_reference(c_tilde, self.k)

    def tau_star_reference(self, c_tilde: np.ndarray) -> np.ndarray:
        """tau~*_nLS(c~) [-] by numerical integration of eq. (2.36)."""
        return tau_star_reference(c_tilde, self.k)

    def star(self, a: float) -> StarValues:  # replaced per instance by the table's method
        """Scalar f~*, tau~* and slopes at a = |c~| (f~* <= 0 there), for the control loop."""
        return self._table.star(a)

    def values(self, a: float) -> tuple[float, float]:  # replaced per instance, as star
        """Scalar (f~*(a), tau~*(a)) at a = |c~|, no slopes."""
        return self._table.values(a)

    def point(self, c_tilde: np.ndarray, omega: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """NLS point (f~_tLS, tau~_nLS) = -sign(omega) (f~*, tau~*), eqs. (2.39)-(2.40)."""
        s = -np.sign(omega)
        return s * self.ft_star(c_tilde), s * self.tau_star(c_tilde)

    def sigma_abs(self, c_tilde: np.ndarray, gamma: float) -> np.ndarray:
        """|sigma|(c~) = |f~*|^(gamma+1) / tau~* [-], right side of eq. (2.53)."""
        return np.abs(self.ft_star(c_tilde)) ** (gamma + 1.0) / self.tau_star(c_tilde)


class LimitSurfaceCache:
    """Owner of one LimitSurface per k, so that loops and skills share tables (build ~0.3 s)."""

    def __init__(self, intervals: int = DEFAULT_INTERVALS) -> None:
        self.intervals = intervals
        self._surfaces: dict[float, LimitSurface] = {}

    def get(self, k: float) -> LimitSurface:
        """The LimitSurface of shape k, built on first use."""
        key = float(k)
        if key not in self._surfaces:
            self._surfaces[key] = LimitSurface(key, self.intervals)
        return self._surfaces[key]


def sigma_abs_of_wrench(
    f_t: float, tau_n: float, mu: float, delta: float, gamma: float, xi_nu_k: float
) -> float:
    """|sigma| = 2 xi nu delta |f_t|^(gamma+1) / (mu^gamma |tau_n|) [-], eq. (2.50); no f_n."""
    return 2.0 * xi_nu_k * delta * abs(f_t) ** (gamma + 1.0) / (mu**gamma * abs(tau_n))


__all__ = ["LimitSurface", "LimitSurfaceCache", "StarValues", "sigma_abs_of_wrench"]
