"""The one place the plant and the controller's model meet: the plant's emergent limit surface.

The simulated pads are driven kinematically (as the rubbing rig of appendix B.2 does) through
steady rotations about CoRs at several distances c, and pure translations, at several normal
forces. The friction wrench that the per-element bristles produce is normalised by
mu f_n (2.15) and tau_nmax (2.28) and compared with the contact model's limit surface
`skills.contact.LimitSurface` (table and reference integral of (2.35)-(2.36)). The plant codes
no limit surface: agreement is a property of the discretised per-element friction, not of
shared code.
"""

from __future__ import annotations

import numpy as np
import pytest

from runner.backends.sim.bristle_field import BristleField
from runner.backends.sim.contact_patch import PadParams
from skills.contact import LimitSurface, xi_nu

MU = 0.6
OMEGA = 0.5  # [rad/s]
C_TILDES = (0.0, 0.05, 0.2, 0.5, 0.8, 1.0, 1.3, 2.0, 4.0, 20.0)
FORCES = (1.0, 5.0, 15.0)  # [N]
TOLERANCE = 0.02  # "within a few percent", on the normalised values


@pytest.fixture(scope="module")
def limit_surface() -> LimitSurface:
    return LimitSurface(PadParams().k)


def steady_wrench(
    pad: PadParams, f_n: float, c: float, omega: float, steps: int = 150
) -> np.ndarray:
    """Friction (f_x, f_y, tau) on the object of one pad rotating at omega about CoR (c, 0)."""
    field = BristleField(pad, MU, beta_A=0.0, dt=1e-3)
    field.set_normal_forces(np.array([f_n, f_n]))
    v_origin = (0.0, -omega * c)  # omega e_z x (0 - c e_x), eq. (2.62)
    for _ in range(steps):
        field.drive(v_origin, omega)
    return field.pad_wrenches()[0]


def measured_nls(pad: PadParams, f_n: float) -> np.ndarray:
    """Normalised (c~, f~_t, tau~_n) of the emergent LS at f_n [N]. Shape (len(C_TILDES), 3)."""
    rho = pad.delta * f_n**pad.gamma
    tau_max = 2.0 * MU * xi_nu(pad.k) * pad.delta * f_n ** (pad.gamma + 1.0)  # (2.28)
    rows = []
    for c_tilde in C_TILDES:
        w = steady_wrench(pad, f_n, c_tilde * rho, OMEGA)
        rows.append((c_tilde, w[1] / (MU * f_n), w[2] / tau_max))
    return np.array(rows)


@pytest.mark.parametrize("f_n", FORCES)
def test_emergent_limit_surface_matches_the_contact_model(
    f_n: float, limit_surface: LimitSurface
) -> None:
    """(f~_t, tau~_n) of the plant = -sign(omega) (f~*(c~), tau~*(c~)), eqs. (2.39)-(2.40)."""
    nls = measured_nls(PadParams(), f_n)
    c = nls[:, 0]
    expected_f = -np.sign(OMEGA) * limit_surface.ft_star_reference(c)
    expected_tau = -np.sign(OMEGA) * limit_surface.tau_star_reference(c)
    gap_f = np.abs(nls[:, 1] - expected_f)
    gap_tau = np.abs(nls[:, 2] - expected_tau)
    gap_table = np.abs(nls[:, 2] + limit_surface.tau_star(c))
    print(
        f"\nf_n={f_n:5.1f} N  LS gap: max |df~_t| {gap_f.max():.4f}, max |dtau~_n| {gap_tau.max():.4f}, "
        f"vs fast table |dtau~_n| {gap_table.max():.4f}"
    )
    assert gap_f.max() < TOLERANCE
    assert gap_tau.max() < TOLERANCE
    assert gap_table.max() < TOLERANCE


def test_pure_translation_gives_coulomb_friction() -> None:
    """c~ -> inf: |f_t| -> mu f_n (2.15) and tau_n -> 0 (2.14), in any direction."""
    pad, f_n = PadParams(), 4.0
    field = BristleField(pad, MU, beta_A=0.0, dt=1e-3)
    field.set_normal_forces(np.array([f_n, f_n]))
    v = (0.01 * np.cos(0.7), 0.01 * np.sin(0.7))
    for _ in range(100):
        field.drive(v, 0.0)
    w = field.pad_wrenches()[0]
    assert np.hypot(w[0], w[1]) == pytest.approx(MU * f_n, rel=1e-3)
    assert np.dot(w[:2], v) < 0.0  # opposes the slip
    assert abs(w[2]) < 1e-6


def test_pure_rotation_gives_the_maximum_torsional_friction() -> None:
    """c~ = 0: |tau_n| = tau_nmax = 2 mu xi_k nu_k delta f_n^(gamma+1) (2.28), for either finger."""
    pad, f_n = PadParams(), 6.0
    w = steady_wrench(pad, f_n, 0.0, -OMEGA)
    tau_max = 2.0 * MU * xi_nu(pad.k) * pad.delta * f_n ** (pad.gamma + 1.0)
    assert w[2] == pytest.approx(tau_max, rel=5e-3)
    assert abs(w[1]) < 1e-6
