"""The translational rub of appendix B.2 on the simulator recovers the product's true μ and β_A.

Not a model tested against itself: the estimator is (B.3)-(B.5) on per-finger forces, the
plant sums per-element dry + viscous bristle friction over discretised pressure patches
(runner/backends/sim/bristle_field.py) and reads its truth from the product's `sim:` block.
"""

from __future__ import annotations

import shutil

import pytest

from runner.backends.sim.sim_backend import SimBackend
from runner.registry import SkillRegistry
from skills.exceptions import NoRubRigError
from skills.rub_calibration import RubCalibration, calibrate_on, calibrate_product
from tests.perception.conftest import ROOT


@pytest.mark.parametrize("name", ["P_A", "P_B"])
def test_rub_recovers_true_mu_within_5_percent_and_beta_within_30_percent(cell, product, name):
    obj = product(name)
    calibration = calibrate_on(SimBackend.from_cell(cell, seed=0), cell, obj)
    assert calibration.fit.mu == pytest.approx(obj.sim.mu, rel=0.05)
    assert calibration.fit.beta_A == pytest.approx(obj.sim.beta_A, rel=0.30)


def test_faster_strokes_rub_harder(cell, product):
    """f_tf grows with v_t at the same f_n (B.3): the viscous term is there to be estimated."""
    record = calibrate_on(SimBackend.from_cell(cell, seed=0), cell, product("P_A")).record
    sliding = [record.f_t[record.phase == k].mean() for k in (1, 2, 3, 4)]
    assert sliding == sorted(sliding)
    rest = record.f_t[record.phase == -1].mean()
    assert rest < sliding[0]


def test_calibrate_product_prepares_the_yaml_change_without_writing(tmp_path, cell, product):
    """What the CLI shows before asking: the diff of the product file; the file is not yet touched."""
    path = tmp_path / "P_A.yaml"
    shutil.copy(ROOT / "objects" / "P_A.yaml", path)
    result = calibrate_product(SimBackend.from_cell(cell, seed=0), cell, product("P_A"), path)
    assert path.read_text() == result.rewrite.old
    assert f"+mu: {result.calibration.fit.mu:.3f}" in result.rewrite.diff()


def test_the_procedure_registers_as_a_skill_with_checked_parameters():
    """The CLI can reach it through the registry (the runner imports no friction code)."""
    registry = SkillRegistry()
    info = registry.register(RubCalibration)
    assert info.name == "rub_calibration"
    settings = RubCalibration(info.params_model(speeds=[0.01, 0.03], f_n=4.0)).settings()
    assert settings.speeds == (0.01, 0.03) and settings.f_n == 4.0


def test_a_backend_that_cannot_hold_the_product_is_refused_by_name(cell, product):
    """The skill asks the backend for its rig (the contract's RubbingBackend); an arm alone has none."""

    class ArmOnly:
        pass

    with pytest.raises(NoRubRigError, match="ArmOnly cannot hold a product"):
        calibrate_on(ArmOnly(), cell, product("P_A"))
