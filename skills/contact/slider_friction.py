"""Friction of the planar slider referred to the CoR axis: (3.12), sigma_1 (3.14), g (3.15)."""

from __future__ import annotations

from skills.contact.contact_params import ContactParams
from skills.contact.limit_surface import LimitSurface


def torque_about_cor(f_t: float, tau_n: float, c: float) -> float:
    """tau^CoR = tau^CoP - c f^CoP [N m], eq. (3.12); c [m] the CoR abscissa in the contact frame."""
    return tau_n - c * f_t


def slip_output(
    f_t: float, tau_n: float, c_tilde: float, f_n: float, params: ContactParams
) -> float:
    """Measured generalised friction y = sigma0 zeta + sigma1 omega [N m], eq. (3.26).

    (f_t, tau_n) is the friction on the slider, which opposes omega (2.43); y is minus its
    torque about the CoR (3.12), so that y has the sign of omega while sliding, as in (3.9).
    """
    return -torque_about_cor(f_t, tau_n, c_tilde * params.radius(f_n))


def sigma1(f_n: float, c_tilde: float, params: ContactParams, fingers: int = 1) -> float:
    """Viscous coefficient about the CoR pi rho^4 beta_A (c~^2 + 1/2) [N m s/rad], eq. (3.14).

    fingers = 2 doubles it for a symmetric parallel grasp, f_n being either finger's load (remark 3.4).
    """
    rho = params.radius(f_n)
    return fingers * 3.141592653589793 * rho**4 * params.beta_A * (c_tilde * c_tilde + 0.5)


def max_dry_torque(
    f_n: float, c_tilde: float, params: ContactParams, ls: LimitSurface, fingers: int = 1
) -> float:
    """g = tau~* tau_nmax + |c f~*| f_tmax [N m], eq. (3.15); fingers = 2 doubles it (remark 3.4)."""
    ft_star, tau_star = ls.values(abs(c_tilde))
    c = abs(c_tilde) * params.radius(f_n)
    return fingers * (tau_star * params.tau_max(f_n) - c * ft_star * params.ft_max(f_n))
