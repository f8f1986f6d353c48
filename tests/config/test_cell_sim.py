"""The cell's `sim:` truth: a pad stiffness derived from its material, beliefs that differ from it."""

from __future__ import annotations

from pathlib import Path

import pytest

from runner.config.cell_sim import PadMaterial, PadTruth
from runner.config.loader import ConfigLoader
from runner.registry import SkillRegistry

ROOT = Path(__file__).resolve().parents[2]
SHIPPED = [ROOT / "cells" / "action_cube.yaml", ROOT / "cells" / "ur5e_cube.yaml"]


@pytest.fixture(scope="module", params=SHIPPED, ids=lambda p: p.stem)
def cell(request):
    loader = ConfigLoader(SkillRegistry())
    loaded = loader.load(request.param, "cell")
    assert loaded is not None, loader.issues
    return loaded


def test_a_shipped_pad_is_as_soft_in_torsion_as_silicone(cell) -> None:
    """Mindlin with G 0.1-0.5 MPa and a ~7 mm contact: 0.2-1 N m/rad, not table 3.1's 50."""
    k_t = cell.sim.pad.torsional_stiffness()
    assert 0.2 <= k_t <= 1.0
    assert k_t < cell.pad.sigma0 / 20.0  # the controller's observer believes a stiffer pad


def test_a_shipped_truth_differs_from_what_the_controller_believes(cell) -> None:
    truth, belief = cell.sim, cell
    assert truth.pad.k != belief.pad.k and truth.pad.delta != belief.pad.delta
    assert truth.tactile.torque_gain < 1.0 and truth.tactile.cross_talk > 0.0
    assert truth.tactile.force_noise == belief.tactile.force_noise  # a datasheet value, known


def test_the_torsional_stiffness_is_mindlins_of_the_contact_at_the_reference_force() -> None:
    """k_t = (16/3) G a^3 with a = delta f^gamma (2.24); G doubled doubles it."""
    pad = PadTruth(delta=0.005, gamma=0.25, material=PadMaterial(shear_modulus=2e5))
    a = 0.005 * 5.0**0.25
    assert pad.torsional_stiffness() == pytest.approx(16.0 / 3.0 * 2e5 * a**3)
    stiffer = pad.model_copy(update={"material": PadMaterial(shear_modulus=4e5)})
    assert stiffer.torsional_stiffness() == pytest.approx(2.0 * pad.torsional_stiffness())
    assert pad.shear_stiffness() * 3.141592653589793 * a**4 / 2.0 == pytest.approx(
        pad.torsional_stiffness()
    )
