"""Reference normalized LS functions f~*_tLS, tau~*_nLS by numerical integration, eqs. (2.35)-(2.36).

The angular integral is done in closed form with complete elliptic integrals (Carlson
forms, which stay exact as the modulus m -> 0), leaving one radial integral per point.
Its logarithmic singularity at r~ = |c~| (where m -> 1) and the edge behaviour
(1 - r~^k)^(1/k) at r~ = 1 sit at interval ends, which tanh-sinh quadrature
integrates to full precision; the radial interval is split at r~ = |c~| for that reason.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.integrate import tanhsinh
from scipy.special import elliprd, elliprf

from skills.contact.pressure import nu, xi

_RTOL = 1e-12


def _angular_integrals(r: np.ndarray, c: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Closed forms of int_0^2pi (r cos t - c)/D dt and int_0^2pi (r - c cos t)/D dt, c >= 0.

    D = sqrt(r^2 + c^2 - 2 r c cos t); with m = 4rc/(r+c)^2, int dt/D = 4K/(r+c) and
    int cos t/D dt = 4/(r+c) (2(K-E)/m - K), where K = R_F(0,1-m,1), (K-E)/m = R_D(0,1-m,1)/3.
    """
    s = np.maximum(r + c, 1e-300)
    # m = 1 only at r = c exactly, a measure-zero point of an integrable log singularity;
    # stopping one ulp short keeps K finite there without changing the integral.
    m = np.clip(4.0 * r * c / (s * s), 0.0, 1.0 - 2.0**-52)
    k_ell = elliprf(0.0, 1.0 - m, 1.0)
    k_minus_e_over_m = elliprd(0.0, 1.0 - m, 1.0) / 3.0
    a_one = 4.0 * k_ell / s
    a_cos = 4.0 / s * (2.0 * k_minus_e_over_m - k_ell)
    return r * a_cos - c * a_one, r * a_one - c * a_cos


def _shape(r: np.ndarray, k: float) -> np.ndarray:
    if math.isinf(k):
        return np.ones_like(r)
    return np.clip(1.0 - r**k, 0.0, None) ** (1.0 / k)


def _ft_integrand(r: np.ndarray, c: np.ndarray, k: float) -> np.ndarray:
    return r * _shape(r, k) * _angular_integrals(r, c)[0]


def _tau_integrand(r: np.ndarray, c: np.ndarray, k: float) -> np.ndarray:
    return r * r * _shape(r, k) * _angular_integrals(r, c)[1]


def _radial_integral(integrand, a: np.ndarray, k: float) -> np.ndarray:
    """int_0^1 integrand(r, a) dr for a >= 0, split at r = min(a, 1)."""
    split = np.minimum(a, 1.0)
    total = np.zeros_like(a)
    for lo, hi in ((np.zeros_like(a), split), (split, np.ones_like(a))):
        nonempty = hi > lo
        if np.any(nonempty):
            # k is closed over: tanhsinh broadcasts args into arrays.
            res = tanhsinh(
                lambda r, c: integrand(r, c, k),
                lo[nonempty],
                hi[nonempty],
                args=(a[nonempty],),
                rtol=_RTOL,
                atol=1e-15,
                maxlevel=14,
            )
            total[nonempty] += res.integral
    return total


def ft_star_reference(c_tilde: np.ndarray, k: float) -> np.ndarray:
    """f~*_tLS(c~) [-] by integration of eq. (2.35), odd in c~ (-> -sign(c~) at infinity)."""
    c = np.asarray(c_tilde, dtype=float)
    a = np.abs(c).ravel()
    out = np.full_like(a, -1.0)  # the c~ -> inf limit, eq. (2.15)
    finite = np.isfinite(a)
    out[finite] = xi(k) / math.pi * _radial_integral(_ft_integrand, a[finite], k)
    return (np.sign(c).ravel() * out).reshape(c.shape)


def tau_star_reference(c_tilde: np.ndarray, k: float) -> np.ndarray:
    """tau~*_nLS(c~) [-] by integration of eq. (2.36), even in c~, 1 at c~ = 0, 0 at infinity."""
    c = np.asarray(c_tilde, dtype=float)
    a = np.abs(c).ravel()
    out = np.zeros_like(a)  # the c~ -> inf limit, eq. (2.14)
    finite = np.isfinite(a)
    out[finite] = _radial_integral(_tau_integrand, a[finite], k) / (2.0 * math.pi * nu(k))
    return out.reshape(c.shape)
