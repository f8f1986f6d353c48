"""Identification of the contact parameters, appendix B.2: delta, gamma (B.1), k and the torque
scale (B.2), mu, beta_A (B.3)-(B.5)."""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from scipy.optimize import brentq, curve_fit

from skills.contact.contact_params import ContactParams
from skills.contact.exceptions import ContactModelError
from skills.contact.pressure import xi_nu

_K_SEARCH_MAX = 1e4  # beyond this xi_k nu_k equals 1/3 to 1e-4: the uniform limit


class RadiusFit(NamedTuple):
    """delta [m/N^gamma], gamma [-] of rho = delta f_n^gamma (2.24) and the rms residual [m]."""

    delta: float
    gamma: float
    rms: float


class ShapeFit(NamedTuple):
    """k [-] from the mean xi_k nu_k, and the k interval spanned by the samples' xi_k nu_k."""

    k: float
    xi_nu_mean: float
    k_low: float
    k_high: float


class RubFit(NamedTuple):
    """mu [-] from the rest samples (B.4), beta_A [N s/m^3] from the moving ones (B.5)."""

    mu: float
    beta_A: float


def radius_from_penetration(delta_z: np.ndarray, pad_radius: float) -> np.ndarray:
    """rho = sqrt(2 r_p dz - dz^2) [m] for a penetration dz [m] of a spherical pad of radius
    r_p = pad_radius [m] (the cell's `pad.radius`), eq. (B.1)."""
    dz = np.asarray(delta_z, dtype=float)
    return np.sqrt(np.clip(2.0 * pad_radius * dz - dz * dz, 0.0, None))


def fit_radius_model(f_n: np.ndarray, rho: np.ndarray) -> RadiusFit:
    """Least-squares fit of rho = delta f_n^gamma on rho itself (B.2), log-linear start."""
    f_n, rho = np.asarray(f_n, dtype=float), np.asarray(rho, dtype=float)
    keep = (f_n > 0) & (rho > 0)
    if keep.sum() < 2:
        raise ContactModelError(
            "fit_radius_model needs >= 2 samples with f_n > 0, rho > 0", int(keep.sum())
        )
    gamma0, log_delta0 = np.polyfit(np.log(f_n[keep]), np.log(rho[keep]), 1)
    (delta, gamma), _ = curve_fit(
        lambda f, d, g: d * f**g, f_n[keep], rho[keep], p0=(math.exp(log_delta0), gamma0)
    )
    rms = float(np.sqrt(np.mean((delta * f_n[keep] ** gamma - rho[keep]) ** 2)))
    return RadiusFit(float(delta), float(gamma), rms)


def xi_nu_from_torque(
    tau_n_max: np.ndarray, f_n: np.ndarray, mu: float, delta: float, gamma: float
) -> np.ndarray:
    """xi_k nu_k = tau_nmax / (2 mu delta f_n^(gamma+1)) [-], eq. (B.2)."""
    return np.asarray(tau_n_max, dtype=float) / (
        2.0 * mu * delta * np.asarray(f_n, dtype=float) ** (gamma + 1.0)
    )


def k_from_xi_nu(value: float) -> float:
    """Invert the increasing map k -> xi_k nu_k (Fig. B.5) on [2, inf); Hertz k=2 is the lower end."""
    low, high = xi_nu(2.0), 1.0 / 3.0
    if not low <= value < high:
        raise ContactModelError(f"xi_k nu_k must be in [{low:.5f}, 1/3) for k in [2, inf)", value)
    if value >= xi_nu(_K_SEARCH_MAX):
        return math.inf
    return float(brentq(lambda k: xi_nu(k) - value, 2.0, _K_SEARCH_MAX, xtol=1e-10))


def fit_pressure_shape(
    tau_n_max: np.ndarray, f_n: np.ndarray, mu: float, delta: float, gamma: float
) -> ShapeFit:
    """k from measured maximum torques at several f_n (B.2), with the range the samples span."""
    values = xi_nu_from_torque(tau_n_max, f_n, mu, delta, gamma)
    clip = (xi_nu(2.0), math.nextafter(1.0 / 3.0, 0.0))
    mean = float(np.clip(values.mean(), *clip))
    return ShapeFit(
        k_from_xi_nu(mean),
        mean,
        k_from_xi_nu(float(np.clip(values.min(), *clip))),
        k_from_xi_nu(float(np.clip(values.max(), *clip))),
    )


def fit_rub(
    f_t: np.ndarray,
    f_n: np.ndarray,
    v_t: np.ndarray,
    delta: float,
    gamma: float,
    v_rest: float = 1e-6,
) -> RubFit:
    """mu = f_t/f_n at rest (B.4); beta_A = (f_t - mu f_n)/(pi rho^2 v_t) by least squares (B.5).

    f_t [N] tangential friction, f_n [N], v_t [m/s] rubbing speed; rho from (2.24).
    """
    f_t, f_n, v_t = (np.abs(np.asarray(x, dtype=float)) for x in (f_t, f_n, v_t))
    rest, moving = v_t <= v_rest, v_t > v_rest
    if not rest.any() or not moving.any():
        raise ContactModelError("fit_rub needs samples at rest and moving (v_rest [m/s])", v_rest)
    mu = float(np.sum(f_t[rest] * f_n[rest]) / np.sum(f_n[rest] ** 2))
    regressor = math.pi * (delta * f_n[moving] ** gamma) ** 2 * v_t[moving]
    beta = float(np.sum(regressor * (f_t[moving] - mu * f_n[moving])) / np.sum(regressor**2))
    return RubFit(mu, beta)


def fit_rub_sliding(
    f_t: np.ndarray, f_n: np.ndarray, v_t: np.ndarray, delta: float, gamma: float
) -> RubFit:
    """mu and beta_A together from steady sliding at several speeds: (B.3) in least squares.

    f_tf = mu f_n + beta_A pi rho^2 v_t (B.3) is linear in (mu, beta_A): its intercept at
    v_t = 0 is the Coulomb part. f_t [N], f_n [N], v_t [m/s] > 0 (at least two speeds); rho (2.24).
    """
    f_t, f_n, v_t = (np.abs(np.asarray(x, dtype=float)) for x in (f_t, f_n, v_t))
    if np.unique(np.round(v_t, 4)).size < 2:
        raise ContactModelError("fit_rub_sliding needs sliding samples at two speeds or more", v_t)
    A = np.column_stack([f_n, math.pi * (delta * f_n**gamma) ** 2 * v_t])
    (mu, beta), *_ = np.linalg.lstsq(A, f_t, rcond=None)
    return RubFit(float(mu), float(beta))


class TorqueScaleFit(NamedTuple):
    """scale [-]: the measured maximum torque over the model's 2 mu xi_k nu_k delta f_n^(gamma+1)
    (B.2); viscous [N s/m^3]: the torsional viscous coefficient per area as measured (scale beta_A)."""

    scale: float
    viscous: float


def fit_torque_scale(
    tau_n: np.ndarray, f_n: np.ndarray, omega: np.ndarray, params: ContactParams
) -> TorqueScaleFit:
    """The torque scale from steady torsional sliding at several speeds, (B.2) with a viscous term.

    |tau_n| = scale tau_max(f_n) + viscous pi rho^4 |omega| / 2 in least squares: tau_max (2.28) of
    the controller's `params` (its believed pad, the rub's mu), rho (2.24); the viscous torque of a
    uniform beta_A over the patch (integral of beta_A omega r^2 dA). tau_n [N m], f_n [N], omega
    [rad/s] per finger; at least two speeds.
    """
    tau, f_n, w = (np.abs(np.asarray(x, dtype=float)) for x in (tau_n, f_n, omega))
    if np.unique(np.round(w, 2)).size < 2:
        raise ContactModelError("fit_torque_scale needs sliding samples at two speeds or more", w)
    model = np.array([params.tau_max(f) for f in f_n])
    rho = np.array([params.radius(f) for f in f_n])
    A = np.column_stack([model, math.pi * rho**4 * w / 2.0])
    (scale, viscous), *_ = np.linalg.lstsq(A, tau, rcond=None)
    return TorqueScaleFit(float(scale), float(viscous))
