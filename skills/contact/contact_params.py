"""Parameters of one soft contact: friction (mu, beta_A) and pad (delta, gamma, k)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from skills.contact.exceptions import ContactModelError
from skills.contact.pressure import check_shape_k, xi_nu


@dataclass(frozen=True)
class ContactParams:
    """Soft contact model parameters; defaults for delta, gamma from table 3.1, k = 4 from B.2.

    mu [-] Coulomb coefficient; beta_A [N s/m^3] viscous coefficient per unit area (2.56);
    delta [m/N^gamma], gamma [-] radius model (2.24); k [-] pressure shape (2.23).
    """

    mu: float
    beta_A: float
    delta: float = 0.004824
    gamma: float = 0.2545
    k: float = 4.0
    xi_nu: float = field(init=False, repr=False)

    def __post_init__(self) -> None:
        for name in ("mu", "delta"):
            value = getattr(self, name)
            if not (value > 0.0 and math.isfinite(value)):
                raise ContactModelError(f"ContactParams.{name} must be finite and > 0", value)
        if not (self.beta_A >= 0.0 and math.isfinite(self.beta_A)):
            raise ContactModelError("ContactParams.beta_A must be finite and >= 0", self.beta_A)
        if not (0.0 <= self.gamma <= 1.0):
            raise ContactModelError(
                "ContactParams.gamma must be in [0, 1] (1/3 is Hertz)", self.gamma
            )
        check_shape_k(self.k)
        object.__setattr__(self, "xi_nu", xi_nu(self.k))

    def radius(self, f_n: float) -> float:
        """Contact radius rho [m], eq. (2.24)."""
        return self.delta * max(f_n, 0.0) ** self.gamma

    def ft_max(self, f_n: float) -> float:
        """Maximum tangential friction mu f_n [N], eq. (2.15)."""
        return self.mu * max(f_n, 0.0)

    def tau_max(self, f_n: float) -> float:
        """Maximum torsional friction 2 mu xi_k nu_k delta f_n^(gamma+1) [N m], eq. (2.28)."""
        return 2.0 * self.mu * self.xi_nu * self.delta * max(f_n, 0.0) ** (self.gamma + 1.0)

    def viscous_gain(self, f_n: float) -> float:
        """kappa = pi delta^3 beta_A f_n^(3 gamma - 1) / mu [s/rad], the factor of (2.71)-(2.72)."""
        return (
            math.pi
            * self.delta**3
            * self.beta_A
            * max(f_n, 1e-300) ** (3.0 * self.gamma - 1.0)
            / self.mu
        )
