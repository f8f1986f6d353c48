"""Slipping avoidance: f_n = k_s f_nLS + |C_d(s) omega_hat|, eqs. (3.49)-(3.52)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

from skills.contact.discrete_transfer_function import DiscreteTransferFunction
from skills.contact.exceptions import ContactModelError
from skills.contact.grasp_estimator import GraspEstimate
from skills.safety_gain import STATIC_SAFETY_GAIN


@dataclass(frozen=True)
class SlippingAvoidanceConfig:
    """k_s [-] (skills.safety_gain); C_d = k_d (s+z_d)/(s+p_d), k_d [N s/rad], z_d, p_d [rad/s] (Section 3.5.1).

    f_min, f_max [N] bound the command (FACTS: 1 N minimum, 10 N per finger in use);
    dynamic_max [N] bounds |C_d omega_hat| (FACTS: the deployed loop saturated it at 10 N).
    """

    k_s: float = STATIC_SAFETY_GAIN
    k_d: float = 10.0
    z_d: float = 250.0
    p_d: float = 7.0
    f_min: float = 1.0
    f_max: float = 10.0
    dynamic_max: float = 10.0

    def __post_init__(self) -> None:
        if not self.k_s >= 1.0:
            raise ContactModelError("k_s must be >= 1 (3.49)", self.k_s)
        if not (self.z_d > self.p_d >= 0.0 and self.k_d >= 0.0):
            raise ContactModelError(
                "C_d needs z_d > p_d >= 0 and k_d >= 0 (3.52)", (self.k_d, self.z_d, self.p_d)
            )
        if not 0.0 <= self.f_min <= self.f_max:
            raise ContactModelError(
                "force limits need 0 <= f_min <= f_max", (self.f_min, self.f_max)
            )


class DynamicGains(NamedTuple):
    """C_d(s) = k_d (s + z_d) / (s + p_d) of (3.52): k_d [N s/rad], z_d, p_d [rad/s]."""

    k_d: float
    z_d: float
    p_d: float


# Section 3.5.1: "tuned in a worst case scenario to the values k_d = 10, p_d = 7, z_d = 250".
THESIS_GAINS = DynamicGains(10.0, 250.0, 7.0)


def deployed_gains(p: float = 13.0, dc_gain: float = 35.0, corner: float = 1.43) -> DynamicGains:
    """The author's deployed C_d (FACTS): p + F(s), F a first-order low-pass, in the form of (3.52).

    p + K / (1 + s/w_c) = p (s + w_c (1 + K/p)) / (s + w_c): k_d = p [N s/rad], z_d = w_c (1 + K/p),
    p_d = w_c [rad/s]. With p 13, K 35, w_c 1.43 rad/s: 13 (s + 5.28) / (s + 1.43), DC gain 48
    (the thesis' gains: 357) and the same high-frequency gain class (13 against 10).
    """
    if not (p > 0.0 and dc_gain >= 0.0 and corner > 0.0):
        raise ContactModelError(
            "deployed C_d needs p > 0, DC gain >= 0, corner > 0", (p, dc_gain, corner)
        )
    return DynamicGains(p, corner * (1.0 + dc_gain / p), corner)


class GraspForceCommand(NamedTuple):
    """Commanded normal force f_n [N] (per finger, limited) with its static and dynamic parts [N]."""

    f_n: float
    f_static: float
    f_dynamic: float


def clamp(value: float, low: float, high: float) -> float:
    """value limited to [low, high]."""
    return low if value < low else high if value > high else value


class SlippingAvoidanceController:
    """Stateful (the C_d filter) slipping-avoidance law (3.50) at the sensor rate."""

    def __init__(self, config: SlippingAvoidanceConfig = SlippingAvoidanceConfig()) -> None:
        self.config = config
        self.c_d = DiscreteTransferFunction(
            [config.k_d, config.k_d * config.z_d], [1.0, config.p_d]
        )

    def reset(self) -> None:
        """Forget the filter history (e.g. when taking over from another modality)."""
        self.c_d.reset()

    def static_force(self, estimate: GraspEstimate) -> float:
        """k_s f_nLS [N], eq. (3.49)."""
        return self.config.k_s * estimate.f_nls

    def step(self, dt: float, estimate: GraspEstimate) -> GraspForceCommand:
        """f_n = k_s f_nLS + |C_d omega_hat| (3.50)-(3.51), limited to [f_min, f_max]."""
        cfg = self.config
        f_static = self.static_force(estimate)
        f_dynamic = min(abs(self.c_d.step(dt, estimate.omega_hat)), cfg.dynamic_max)
        return GraspForceCommand(
            clamp(f_static + f_dynamic, cfg.f_min, cfg.f_max), f_static, f_dynamic
        )
