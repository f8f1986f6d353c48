"""The plant's pad: radius model (2.24), pressure (2.23), pad stiffness from (B.1)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad

from runner.backends.sim.bristle_field import BristleField
from runner.backends.sim.contact_patch import (
    PadParams,
    contact_radius,
    force_from_penetration,
    penetration_from_force,
    pressure_shape,
    unit_patch,
    xi_k,
)
from runner.config.cell_sim import PadMaterial, PadTruth


def test_pressure_2_23_integrates_to_the_normal_force() -> None:
    """int p dA = f_n: xi_k of (2.25) normalises (1 - r~^k)^(1/k) over the unit disk."""
    for k in (2.0, 4.0, 10.0):
        integral = quad(lambda r, k=k: 2 * math.pi * r * float(pressure_shape(r, k)), 0, 1)[0]
        assert xi_k(k) / math.pi * integral == pytest.approx(1.0, rel=1e-6)


def test_hertz_and_uniform_limits_of_xi_k() -> None:
    """k = 2 is Hertz (xi = 3/2), k -> inf uniform (xi = 1), section 2.2.1."""
    assert xi_k(2.0) == pytest.approx(1.5)
    assert xi_k(math.inf) == 1.0


def test_patch_elements_carry_the_whole_load_over_the_whole_disk() -> None:
    unit = unit_patch(4.0, 8)
    assert unit.load.sum() == pytest.approx(1.0)
    assert unit.area.sum() == pytest.approx(math.pi)
    assert np.all(np.hypot(unit.u_x, unit.u_y) < 1.0)


def test_penetration_force_law_is_consistent_with_b1_and_2_24() -> None:
    """The pad force at penetration dz has the radius (B.1) gives at dz, through (2.24)."""
    pad = PadParams()
    for dz in (2e-4, 1e-3, 2e-3):
        f = force_from_penetration(dz, pad)
        rho_b1 = math.sqrt(2 * pad.radius * dz - dz * dz)
        assert contact_radius(f, pad.delta, pad.gamma) == pytest.approx(rho_b1, rel=1e-9)
        assert penetration_from_force(f, pad) == pytest.approx(dz, rel=1e-9)


def test_pad_stiffens_as_it_is_pressed() -> None:
    """f ~ dz^(1/(2 gamma)) for small dz: the soft pad is a hardening spring."""
    pad = PadParams()
    f1, f2 = force_from_penetration(5e-4, pad), force_from_penetration(1e-3, pad)
    assert f2 / f1 == pytest.approx(2 ** (1 / (2 * pad.gamma)), rel=0.05)


def twist_torques(pad: PadParams, f_n: float, theta: float) -> np.ndarray:
    """Both pads' elastic torque [N m] after twisting the object by theta [rad] in stick."""
    field = BristleField(pad, 0.8, beta_A=0.0, dt=1e-3)
    field.set_normal_forces(np.array([f_n, f_n]))
    for _ in range(10):
        field.drive((0.0, 0.0), theta / 10 / 1e-3)
    field.drive((0.0, 0.0), 0.0)  # at rest: the damping term is gone, the deflection stays
    return field.pad_wrenches()[:, 2]


def test_the_plant_pad_twists_with_the_mindlin_stiffness_of_its_stated_material() -> None:
    """PadParams.from_truth: each pad resists a twist with ~(16/3) G a^3 at the reference force,
    the left pad (1 + s) and the right (1 - s) times it (the per-finger spread)."""
    truth = PadTruth(material=PadMaterial(shear_modulus=3e5, reference_force=5.0))
    pad = PadParams.from_truth(truth)
    torques = twist_torques(pad, 5.0, 1e-5)
    k_left, k_right = -torques / 1e-5
    k_t = truth.torsional_stiffness()
    assert 0.2 < k_t < 1.0  # silicone, not table 3.1's 50 N m/rad
    assert (k_left + k_right) / 2.0 == pytest.approx(k_t, rel=0.03)  # the patch's quadrature
    spread = truth.finger_spread
    assert k_left / k_right == pytest.approx((1.0 + spread) / (1.0 - spread), rel=1e-6)
