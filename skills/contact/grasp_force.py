"""Minimum normal force that keeps a measured friction wrench on the LS, eqs. (3.47)-(3.48)."""

from __future__ import annotations

from skills.contact.contact_params import ContactParams
from skills.contact.cor_solver import CorRegion, CorSolver
from skills.contact.limit_surface import LimitSurface


def f_nls_from_force(f_t: float, ft_star_abs: float, mu: float) -> float:
    """f_nLS = |f_t| / (mu |f~*(c~)|) [N], eq. (3.47); singular at c~ -> 0."""
    return abs(f_t) / (mu * ft_star_abs)


def f_nls_from_torque(tau_n: float, tau_star: float, params: ContactParams) -> float:
    """f_nLS = (|tau_n| / (2 mu xi nu delta tau~*(c~)))^(1/(gamma+1)) [N], eq. (3.48); singular at c~ -> inf."""
    base = abs(tau_n) / (2.0 * params.mu * params.xi_nu * params.delta * tau_star)
    return base ** (1.0 / (params.gamma + 1.0))


def f_nls_at(
    f_t: float, tau_n: float, c_vcor: float, params: ContactParams, ls: LimitSurface
) -> float:
    """f_nLS [N] given the VCoR: (3.47) where |f~*(c~)| >= tau~*(c~), else (3.48)."""
    ft_star, tau_star = ls.values(abs(c_vcor))
    if -ft_star >= tau_star:
        return f_nls_from_force(f_t, -ft_star, params.mu)
    return f_nls_from_torque(tau_n, tau_star, params)


def min_grasp_force(
    f_t: float, tau_n: float, params: ContactParams, solver: CorSolver | None = None
) -> float:
    """f_nLS [N] for friction wrench f_t [N], tau_n [N m], eqs. (3.47)-(3.48).

    The VCoR of the sigma-curve (2.53) is used because it does not depend on f_n. Pass the
    loop's CorSolver to share its LimitSurface and thresholds; 0 when there is no load.
    """
    solver = solver if solver is not None else CorSolver(params)
    estimate = solver.vcor(f_t, tau_n)
    if estimate.region is CorRegion.NO_LOAD:
        return 0.0
    return f_nls_at(f_t, tau_n, estimate.c_vcor, params, solver.ls)
