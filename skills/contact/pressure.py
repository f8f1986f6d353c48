"""Axisymmetric pressure class of Xydas and Kao, eqs. (2.23)-(2.28)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from skills.contact.exceptions import ContactModelError


def check_shape_k(k: float) -> None:
    if not (k > 0.0) or math.isnan(k):
        raise ContactModelError("pressure shape k must be > 0 (2 Hertz, inf uniform)", k)


def xi(k: float) -> float:
    """Pressure normalisation xi_k [-], eq. (2.25); 1.5 for Hertz (k=2), 1 for uniform (k=inf)."""
    check_shape_k(k)
    if math.isinf(k):
        return 1.0
    # log-gamma keeps large k finite: Gamma(1/k) overflows nothing but loses digits.
    log_ratio = math.lgamma(3.0 / k) - math.lgamma(1.0 / k) - math.lgamma(2.0 / k)
    return 1.5 * k * math.exp(log_ratio)


def nu(k: float) -> float:
    """Torque moment nu_k = int_0^1 r^2 (1-r^k)^(1/k) dr [-], eq. (2.27); pi/16 Hertz, 1/3 uniform."""
    check_shape_k(k)
    if math.isinf(k):
        return 1.0 / 3.0
    log_beta = math.lgamma(3.0 / k) + math.lgamma(1.0 + 1.0 / k) - math.lgamma(1.0 + 4.0 / k)
    return math.exp(log_beta) / k


def xi_nu(k: float) -> float:
    """Product xi_k nu_k [-] of eqs. (2.28) and (B.2); increasing from 3pi/32 (k=2) to 1/3 (k=inf)."""
    return xi(k) * nu(k)


def contact_radius(f_n: float, delta: float, gamma: float) -> float:
    """Contact radius rho = delta f_n^gamma [m], eq. (2.24); f_n [N], delta [m/N^gamma]."""
    return delta * max(f_n, 0.0) ** gamma


def f_t_max(f_n: float, mu: float) -> float:
    """Maximum tangential friction mu f_n [N], eq. (2.15)."""
    return mu * max(f_n, 0.0)


def tau_n_max(f_n: float, mu: float, delta: float, gamma: float, k: float) -> float:
    """Maximum torsional friction 2 mu xi_k nu_k delta f_n^(gamma+1) [N m], eq. (2.28)."""
    return 2.0 * mu * xi_nu(k) * delta * max(f_n, 0.0) ** (gamma + 1.0)


@dataclass(frozen=True)
class PressureDistribution:
    """Pressure p(r) of eq. (2.23) for shape k; the radius comes from eq. (2.24)."""

    k: float
    delta: float  # [m/N^gamma]
    gamma: float  # [-]

    def __post_init__(self) -> None:
        check_shape_k(self.k)

    def radius(self, f_n: float) -> float:
        """Contact radius [m] at normal force f_n [N], eq. (2.24)."""
        return contact_radius(f_n, self.delta, self.gamma)

    def shape(self, r_tilde: np.ndarray) -> np.ndarray:
        """Dimensionless profile (1 - r~^k)^(1/k), zero outside the patch; r~ = r/rho."""
        r_tilde = np.abs(np.asarray(r_tilde, dtype=float))
        if math.isinf(self.k):
            return np.where(r_tilde <= 1.0, 1.0, 0.0)
        inside = np.clip(1.0 - r_tilde**self.k, 0.0, None)
        return inside ** (1.0 / self.k)

    def __call__(self, r: np.ndarray, f_n: float) -> np.ndarray:
        """Pressure [Pa] at radius r [m] under normal force f_n [N], eq. (2.23)."""
        rho = self.radius(f_n)
        if rho <= 0.0:
            return np.zeros_like(np.asarray(r, dtype=float))
        return xi(self.k) * f_n / (math.pi * rho**2) * self.shape(np.asarray(r) / rho)
