"""Slip-velocity tracking: f_n = f_bar + C_omega(omega_d - omega_hat), eqs. (3.55)-(3.61)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

from skills.contact.contact_params import ContactParams
from skills.contact.discrete_transfer_function import DiscreteTransferFunction
from skills.contact.exceptions import ContactModelError
from skills.contact.grasp_estimator import GraspEstimate
from skills.contact.pivoting_controller import Feasibility, object_pivoting_feasibility
from skills.contact.slipping_avoidance_controller import clamp
from skills.safety_gain import STATIC_SAFETY_GAIN


@dataclass(frozen=True)
class VelocityControlConfig:
    """C_omega of eq. (3.60) with table 3.2: k_c [N/rad] (magnitude; its sign follows s_u), T [s]."""

    k_c: float = 20.0
    t11: float = 2.639
    t12: float = 8.681
    t21: float = 5.081e-1
    t22: float = 7.53e-2
    k_s: float = STATIC_SAFETY_GAIN
    f_min: float = 1.0
    f_max: float = 10.0
    cor_limit: float = 1.0  # |c~| bound: (3.57)-(3.58) assume |c~| << 1 (object pivoting, 3.6.1)

    def __post_init__(self) -> None:
        if not (self.k_c > 0.0 and min(self.t11, self.t12, self.t21, self.t22) > 0.0):
            raise ContactModelError(
                "C_omega needs k_c > 0 (sign comes from s_u) and T > 0",
                (self.k_c, self.t11, self.t12, self.t21, self.t22),
            )


class VelocityCommand(NamedTuple):
    """Commanded f_n [N], the bias f_bar [N], the tracked omega_d [rad/s] and the feasibility check."""

    f_n: float
    f_bar: float
    omega_d: float
    feasibility: Feasibility


def c_omega_coefficients(
    config: VelocityControlConfig, s_u: float
) -> tuple[list[float], list[float]]:
    """num, den of C_omega(s) = k_c/s (1+sT11)/(1+sT12) (1+sT21)/(1+sT22), eq. (3.60).

    k_c enters with sign -s_u: positive for s_u = -1 as in (3.61), negative for s_u = +1.
    """
    k_c = -s_u * config.k_c
    num = [k_c * config.t11 * config.t21, k_c * (config.t11 + config.t21), k_c]
    den = [config.t12 * config.t22, config.t12 + config.t22, 1.0, 0.0]
    return num, den


def linearized_slip_dynamics(
    f_bar: float, params: ContactParams, inertia: float, s_u: float
) -> tuple[float, float]:
    """(d f_omega/d omega, d f_omega/d f_n) of (3.56) at f_bar with |c~| << 1, eqs. (3.57)-(3.59).

    g ~ 2 mu xi nu delta f_n^(gamma+1), sigma_1 ~ pi/2 beta_A delta^4 f_n^(4 gamma); omega = 0
    at the operating point, so the sigma_1 term only enters d/d omega. Units [1/s], [rad/(s^2 N)].
    """
    p = params
    s1 = 0.5 * 3.141592653589793 * p.beta_A * p.delta**4 * f_bar ** (4.0 * p.gamma)
    dg_dfn = (p.gamma + 1.0) * p.tau_max(f_bar) / f_bar
    return -s1 / inertia, -s_u * dg_dfn / inertia


def load_sign(estimate: GraspEstimate) -> float:
    """s_u from the measured generalised friction y (3.26): at rest sigma0 zeta = y = u (3.20).

    y and omega_hat share the sign convention of the wrench fed to the estimator, so an s_u
    taken this way is consistent with them whatever that convention is.
    """
    return -1.0 if estimate.y < 0.0 else 1.0


class VelocityController:
    """Tracks omega_d with the normal force; s_u = sign of the external torque (3.55).

    f_bar is latched at start() (the static contribution k_s f_nLS before the maneuver)
    and re-latched whenever omega_d returns to 0, as in Section 3.7.1.
    """

    def __init__(self, s_u: float, config: VelocityControlConfig = VelocityControlConfig()) -> None:
        if s_u not in (-1.0, 1.0):
            raise ContactModelError("s_u must be -1 or +1", s_u)
        self.s_u = s_u
        self.config = config
        self.c_omega = DiscreteTransferFunction(*c_omega_coefficients(config, s_u))
        self.f_bar = 0.0

    def start(self, estimate: GraspEstimate) -> None:
        """Latch f_bar = k_s f_nLS and clear the controller state."""
        self.f_bar = self.config.k_s * estimate.f_nls
        self.c_omega.reset()

    def _feasibility(self, omega_d: float, estimate: GraspEstimate) -> Feasibility:
        if omega_d * self.s_u < 0.0:  # Section 3.7: the motion must go the way the load pushes
            return Feasibility(
                False, f"omega_d {omega_d:+.3g} rad/s against the load sign s_u {self.s_u:+.0f}"
            )
        return object_pivoting_feasibility(estimate.c_vcor, self.config.cor_limit)

    def step(self, dt: float, omega_d: float, estimate: GraspEstimate) -> VelocityCommand:
        """f_n = f_bar + C_omega(omega_d - omega_hat) (3.61), clamped; integrator frozen at the limits.

        An omega_d against the load is reported infeasible and replaced by 0 (hold); the
        |c~| check is reported only, since the loop still behaves, just less as designed.
        """
        cfg = self.config
        feasibility = self._feasibility(omega_d, estimate)
        if omega_d * self.s_u < 0.0:
            omega_d = 0.0
        if omega_d == 0.0:
            self.start(estimate)
        raw, state = self.c_omega.peek(dt, omega_d - estimate.omega_hat)
        f_n = clamp(self.f_bar + raw, cfg.f_min, cfg.f_max)
        if f_n == self.f_bar + raw:  # conditional integration: no wind-up against a limit
            self.c_omega.commit(state)
        return VelocityCommand(f_n, self.f_bar, omega_d, feasibility)
