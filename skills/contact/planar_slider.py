"""The 1-DOF planar slider about the CoR: LuGre state zeta and velocity omega, eqs. (3.8)-(3.9)."""

from __future__ import annotations

import math
from typing import NamedTuple

from skills.contact.exceptions import ContactModelError

# RK4 is stable for h |lambda| up to ~2.8 (real and imaginary axes); 2.0 keeps a margin
# while letting a 1-2 kHz loop take one or two sub-steps.
_STEP_RATIO = 2.0
_MAX_SUBSTEPS = 16


class SliderState(NamedTuple):
    """LuGre bristle state zeta [rad] and slip velocity omega [rad/s] about the CoR axis."""

    zeta: float
    omega: float


class SliderLoad(NamedTuple):
    """Inputs held over one step: load torque u [N m], g [N m] (3.15), sigma_1 [N m s/rad] (3.14)."""

    u: float
    g: float
    sigma1: float


def slider_rates(
    zeta: float, omega: float, load: SliderLoad, inertia: float, sigma0: float
) -> tuple[float, float]:
    """(d zeta/dt, d omega/dt) of eqs. (3.8)-(3.9); inertia J [kg m^2], sigma0 [N m/rad]."""
    g = load.g if load.g > 1e-12 else 1e-12  # g -> 0 (no grasp): bristles saturate at once
    d_zeta = omega - sigma0 / g * zeta * abs(omega)
    d_omega = (-sigma0 * zeta - load.sigma1 * omega + load.u) / inertia
    return d_zeta, d_omega


def _rk4(
    zeta: float, omega: float, h: float, load: SliderLoad, inertia: float, sigma0: float, n: int = 1
) -> tuple[float, float]:
    """n RK4 steps of h [s] of slider_rates, written out: the same operations in the same order
    (bit-identical), without a call per stage, as the 500 Hz loop runs it twice a sample."""
    g = load.g if load.g > 1e-12 else 1e-12
    s_g, s1, u, half, sixth = sigma0 / g, load.sigma1, load.u, 0.5 * h, h / 6.0
    for _ in range(n):
        k1z, k1w = omega - s_g * zeta * abs(omega), (-sigma0 * zeta - s1 * omega + u) / inertia
        z, w = zeta + half * k1z, omega + half * k1w
        k2z, k2w = w - s_g * z * abs(w), (-sigma0 * z - s1 * w + u) / inertia
        z, w = zeta + half * k2z, omega + half * k2w
        k3z, k3w = w - s_g * z * abs(w), (-sigma0 * z - s1 * w + u) / inertia
        z, w = zeta + h * k3z, omega + h * k3w
        k4z, k4w = w - s_g * z * abs(w), (-sigma0 * z - s1 * w + u) / inertia
        zeta, omega = (
            zeta + sixth * (k1z + 2.0 * k2z + 2.0 * k3z + k4z),
            omega + sixth * (k1w + 2.0 * k2w + 2.0 * k3w + k4w),
        )
    return zeta, omega


def _fastest_rate(
    zeta: float, omega: float, load: SliderLoad, inertia: float, sigma0: float
) -> float:
    """Largest local eigenvalue magnitude estimate [1/s] of (3.8)-(3.9)."""
    g = load.g if load.g > 1e-12 else 1e-12
    return max(math.sqrt(sigma0 / inertia), load.sigma1 / inertia, sigma0 * abs(omega) / g)


def _relax(x: float, target: float, rate: float, h: float) -> float:
    """Exact flow of x' = rate (target - x) over h."""
    return target + (x - target) * math.exp(-rate * h)


def _split_step(
    zeta: float, omega: float, h: float, load: SliderLoad, inertia: float, sigma0: float
) -> tuple[float, float]:
    """Strang splitting with exact sub-flows: zeta-flow (omega frozen) / omega-flow (zeta frozen).

    Unconditionally stable for the two stiff decaying modes (sigma_1/J and sigma0 |omega|/g);
    only used when RK4 would need more than _MAX_SUBSTEPS (e.g. saturated |c~| = 100, where
    sigma_1 ~ c~^2 makes omega relax in microseconds).
    """
    g = load.g if load.g > 1e-12 else 1e-12

    def zeta_flow(z: float, w: float, dt: float) -> float:
        lam = sigma0 * abs(w) / g
        return z + w * dt if lam == 0.0 else _relax(z, g / sigma0 * math.copysign(1.0, w), lam, dt)

    zeta = zeta_flow(zeta, omega, 0.5 * h)
    if load.sigma1 > 0.0:
        omega = _relax(omega, (load.u - sigma0 * zeta) / load.sigma1, load.sigma1 / inertia, h)
    else:
        omega += h * (load.u - sigma0 * zeta) / inertia
    return zeta_flow(zeta, omega, 0.5 * h), omega


def integrate_slider(
    state: SliderState, dt: float, load: SliderLoad, inertia: float, sigma0: float
) -> SliderState:
    """Advance (3.8)-(3.9) by dt [s]: RK4 in sub-steps short enough to be stable (the normal
    case, one or two at 1 kHz), or the stable split step when that would take too many."""
    if not dt > 0.0:
        raise ContactModelError("slider step dt must be > 0 [s]", dt)
    zeta, omega = state
    substeps = math.ceil(dt * _fastest_rate(zeta, omega, load, inertia, sigma0) / _STEP_RATIO)
    if substeps > _MAX_SUBSTEPS:
        return SliderState(*_split_step(zeta, omega, dt, load, inertia, sigma0))
    return SliderState(*_rk4(zeta, omega, dt / substeps, load, inertia, sigma0, substeps))


class PlanarSlider:
    """Planar slider model (3.8)-(3.9) with explicit state; defaults J, sigma0 of table 3.1."""

    def __init__(
        self,
        inertia: float = 1.1e-3,
        sigma0: float = 50.0,
        state: SliderState = SliderState(0.0, 0.0),
    ) -> None:
        if not (inertia > 0.0 and sigma0 > 0.0):
            raise ContactModelError(
                "PlanarSlider needs inertia > 0 and sigma0 > 0", (inertia, sigma0)
            )
        self.inertia = inertia
        self.sigma0 = sigma0
        self.state = state

    def step(self, dt: float, load: SliderLoad) -> SliderState:
        """Advance by dt [s] under load held constant; returns the new state."""
        self.state = integrate_slider(self.state, dt, load, self.inertia, self.sigma0)
        return self.state

    def output(self, sigma1: float) -> float:
        """y = sigma0 zeta + sigma1 omega [N m], eq. (3.26)."""
        return self.sigma0 * self.state.zeta + sigma1 * self.state.omega
