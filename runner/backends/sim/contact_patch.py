"""A soft pad's circular contact patch, discretised into elements: radius (2.24), pressure (2.23).

The patch lives in the pad plane (x, y of the grasp frame), centred on the grasp axis.
Elements sit on a polar grid of the unit disk; each carries the exact share of the
normal force that the pressure law (2.23) puts on its cell and sits at the cell's
pressure-weighted mean radius, so the pure-translation and pure-rotation limits
(2.15), (2.28) are reproduced to quadrature precision. This is the plant's own copy of
the pressure law: the simulator must not import the controller's model (DESIGN.md).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.integrate import quad

from runner.backends.sim.exceptions import SimParameterError


@dataclass(frozen=True)
class PadParams:
    """True properties of one soft fingertip pad.

    delta [m/N^gamma], gamma [-]: radius model (2.24), appendix B.2; k [-]: pressure class (2.23);
    radius [m]: hemispherical pad radius r_p (B.1); shear_stiffness [N/m^3]: tangential bristle
    stiffness per unit contact area; micro_damping [s]: bristle damping time, sigma1 = sigma0 * t;
    rings [-]: radial resolution of the discretised patch; spread [-]: the left pad's stiffness
    and friction are (1 + spread), the right pad's (1 - spread) times the nominal.
    """

    delta: float = 0.004824
    gamma: float = 0.2545
    k: float = 4.0
    radius: float = 0.025
    shear_stiffness: float = 1.0e10
    micro_damping: float = 2.0e-4
    rings: int = 8
    spread: float = 0.0

    def __post_init__(self) -> None:
        for name in ("delta", "gamma", "k", "radius", "shear_stiffness"):
            if not getattr(self, name) > 0:
                raise SimParameterError(f"pad {name} must be > 0", getattr(self, name))
        if self.micro_damping < 0 or self.rings < 2:
            raise SimParameterError(
                "pad micro_damping must be >= 0 and rings >= 2", (self.micro_damping, self.rings)
            )
        if not 0.0 <= self.spread < 1.0:
            raise SimParameterError("pad spread must be in [0, 1)", self.spread)

    def finger_factors(self, n_pads: int) -> tuple[float, ...]:
        """Stiffness and friction factor [-] of each of n_pads pads (1 + s, 1 - s; one pad: 1)."""
        if n_pads == 1:
            return (1.0,)
        return tuple((1.0 + self.spread * np.linspace(1.0, -1.0, n_pads)).tolist())

    @staticmethod
    def from_truth(truth) -> PadParams:
        """From a cell's `sim.pad:` block (runner.config.cell_sim.PadTruth), the plant's only source.

        The truth states a material; its Mindlin torsional stiffness at the reference force
        (PadTruth.torsional_stiffness) fixes the bristles' stiffness per area.
        """
        return PadParams(
            delta=truth.delta,
            gamma=truth.gamma,
            k=truth.k,
            radius=truth.radius,
            shear_stiffness=truth.shear_stiffness(),
            micro_damping=truth.damping_time,
            spread=truth.finger_spread,
        )


def contact_radius(f_n: float, delta: float, gamma: float) -> float:
    """Contact radius rho = delta f_n^gamma [m], eq. (2.24); f_n [N]."""
    return delta * max(f_n, 0.0) ** gamma


def pressure_shape(r_tilde: np.ndarray | float, k: float) -> np.ndarray:
    """Profile (1 - r~^k)^(1/k) of eq. (2.23), zero outside the unit disk; r~ = r / rho."""
    r = np.abs(np.asarray(r_tilde, dtype=float))
    if math.isinf(k):
        return np.where(r <= 1.0, 1.0, 0.0)
    return np.clip(1.0 - r**k, 0.0, None) ** (1.0 / k)


def xi_k(k: float) -> float:
    """Pressure normalisation xi_k = 3/2 k G(3/k) / (G(1/k) G(2/k)) [-], eq. (2.25)."""
    if math.isinf(k):
        return 1.0
    return 1.5 * k * math.exp(math.lgamma(3.0 / k) - math.lgamma(1.0 / k) - math.lgamma(2.0 / k))


def penetration_for_radius(rho: float, r_p: float) -> float:
    """Pad penetration dz [m] giving contact radius rho [m]: inverse of rho = sqrt(2 r_p dz - dz^2), (B.1)."""
    rho = min(rho, r_p)
    return r_p - math.sqrt(r_p * r_p - rho * rho)


def force_from_penetration(dz: float, pad: PadParams) -> float:
    """Normal force [N] of a pad pressed by dz [m]: (B.1) gives rho, (2.24) inverted gives f_n."""
    if dz <= 0.0:
        return 0.0
    dz = min(dz, pad.radius)
    rho = math.sqrt(2.0 * pad.radius * dz - dz * dz)
    return (rho / pad.delta) ** (1.0 / pad.gamma)


def penetration_from_force(f_n: float, pad: PadParams) -> float:
    """Penetration dz [m] at which a pad carries f_n [N]; inverse of force_from_penetration."""
    return penetration_for_radius(contact_radius(f_n, pad.delta, pad.gamma), pad.radius)


@dataclass(frozen=True)
class UnitPatch:
    """The discretised unit disk. Shapes (N,): positions u_x, u_y [-], area [-], load [-] (sums to 1)."""

    u_x: np.ndarray
    u_y: np.ndarray
    area: np.ndarray
    load: np.ndarray


def _ring_moments(lo: float, hi: float, k: float) -> tuple[float, float]:
    """int p~ r dr and int p~ r^2 dr over [lo, hi] of the unit pressure profile."""
    m1 = quad(lambda r: r * float(pressure_shape(r, k)), lo, hi, limit=200)[0]
    m2 = quad(lambda r: r * r * float(pressure_shape(r, k)), lo, hi, limit=200)[0]
    return m1, m2


def unit_patch(k: float, rings: int) -> UnitPatch:
    """Polar grid of the unit disk with 6(i+1) cells on ring i, staggered by half a cell."""
    xs, ys, areas, loads = [], [], [], []
    for i in range(rings):
        lo, hi = i / rings, (i + 1) / rings
        n = 6 * (i + 1)
        m1, m2 = _ring_moments(lo, hi, k)
        r_eff = m2 / m1 if m1 > 0 else 0.5 * (lo + hi)
        angles = 2.0 * math.pi * (np.arange(n) + 0.5 * (i % 2)) / n
        xs.append(r_eff * np.cos(angles))
        ys.append(r_eff * np.sin(angles))
        areas.append(np.full(n, math.pi * (hi * hi - lo * lo) / n))
        loads.append(np.full(n, 2.0 * math.pi * m1 / n))
    load = np.concatenate(loads)
    return UnitPatch(
        np.concatenate(xs), np.concatenate(ys), np.concatenate(areas), load / load.sum()
    )
