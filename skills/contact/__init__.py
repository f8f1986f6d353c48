"""The soft contact model: the controller's model of chapters 2-3 and appendix B of the thesis."""

from skills.contact.contact_params import ContactParams
from skills.contact.exceptions import ContactModelError
from skills.contact.limit_surface import LimitSurface, sigma_abs_of_wrench
from skills.contact.limit_surface_table import StarValues
from skills.contact.pressure import (PressureDistribution, contact_radius, f_t_max, nu, tau_n_max,
                                     xi, xi_nu)

__all__ = [
    "ContactModelError", "ContactParams", "LimitSurface", "PressureDistribution", "StarValues",
    "contact_radius", "f_t_max", "nu", "sigma_abs_of_wrench", "tau_n_max", "xi", "xi_nu",
]
