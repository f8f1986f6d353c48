"""Forward LS with viscous friction: the friction wrench of a motion, eqs. (2.67)-(2.74)."""

from __future__ import annotations

import math
from typing import NamedTuple

from skills.contact.contact_params import ContactParams
from skills.contact.limit_surface import LimitSurface


class Wrench(NamedTuple):
    """Planar friction wrench in the contact frame at the CoP: f_t [N] along y, tau_n [N m] about z."""

    f_t: float
    tau_n: float


def _sign(x: float) -> float:
    return float(x > 0.0) - float(x < 0.0)


def viscous_wrench(c: float, omega: float, f_n: float, params: ContactParams) -> Wrench:
    """Viscous f_tv = pi beta delta^2 f_n^2g omega c, tau_nv = -pi/2 beta delta^4 f_n^4g omega; (2.69)-(2.70).

    c [m] CoR abscissa, omega [rad/s], f_n [N].
    """
    rho = params.radius(f_n)
    area_beta = math.pi * rho * rho * params.beta_A
    return Wrench(area_beta * omega * c, -0.5 * area_beta * rho * rho * omega)


def dry_wrench(
    c_tilde: float, omega: float, f_n: float, params: ContactParams, ls: LimitSurface
) -> Wrench:
    """Dry LS wrench (f_tLS, tau_nLS) = -sign(omega) (f~* f_tmax, tau~* tau_nmax); (2.39)-(2.40), (2.32)."""
    s = _sign(omega)
    values = ls.star(abs(c_tilde))
    ft_star = -_sign(c_tilde) * abs(values.ft)
    return Wrench(-s * ft_star * params.ft_max(f_n), -s * values.tau * params.tau_max(f_n))


def friction_wrench(
    c_tilde: float, omega: float, f_n: float, params: ContactParams, ls: LimitSurface
) -> Wrench:
    """Total friction (dry + viscous) for a rotation omega [rad/s] about CoR c~; (2.58)-(2.59)."""
    dry = dry_wrench(c_tilde, omega, f_n, params, ls)
    visc = viscous_wrench(c_tilde * params.radius(f_n), omega, f_n, params)
    return Wrench(dry.f_t + visc.f_t, dry.tau_n + visc.tau_n)


def normalized_friction_wrench(
    c_tilde: float, omega: float, f_n: float, params: ContactParams, ls: LimitSurface
) -> Wrench:
    """(f~_tf, tau~_nf) of eqs. (2.73)-(2.74), i.e. friction_wrench over (f_tmax, tau_nmax)."""
    s = _sign(omega)
    values = ls.star(abs(c_tilde))
    ft_star = -_sign(c_tilde) * abs(values.ft)
    kappa_omega = params.viscous_gain(f_n) * omega
    return Wrench(
        -s * ft_star + kappa_omega * c_tilde, -s * values.tau - kappa_omega / (4.0 * params.xi_nu)
    )
