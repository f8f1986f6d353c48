"""The torsional rub of appendix B.2 (B.2) on the simulator finds the torque scale the plant's
sensors and pads make: the estimator is (B.2) on per-finger torques against the controller's
believed pad; the plant's torque comes from its own pad truth (δ, γ, k, material) read through a
sensor with its own force and torque gains (the cell's `sim:` block)."""

from __future__ import annotations

import pytest

from runner.backends.sim.sim_backend import SimBackend
from skills.contact.pressure import xi_nu
from skills.rub_calibration import calibrate_on
from skills.torsional_rub import calibrate_torque_on


def plant_torque_scale(cell, mu_true: float, mu_rub: float) -> float:
    """What a perfect rub reads: the sensor's torque over the controller's model at the force the
    sensor reads (both gains), from the plant's truth; the rig grips with 5 N per pad."""
    pad, sensor, believed = cell.sim.pad, cell.sim.tactile, cell.pad
    f_true = 5.0
    f_read = sensor.force_gain * f_true
    true = sensor.torque_gain * mu_true * xi_nu(pad.k) * pad.delta * f_true ** (pad.gamma + 1)
    model = mu_rub * xi_nu(believed.k) * believed.delta * f_read ** (believed.gamma + 1)
    return true / model


@pytest.mark.parametrize("name", ["P_A", "P_B"])
def test_the_rub_reads_the_torque_scale_the_plant_makes(cell, product, name) -> None:
    obj = product(name)
    mu = calibrate_on(SimBackend.from_cell(cell, seed=0), cell, obj).fit.mu
    calibration = calibrate_torque_on(SimBackend.from_cell(cell, seed=0), cell, obj, mu)
    assert calibration.fit.scale == pytest.approx(
        plant_torque_scale(cell, obj.sim.mu, mu), rel=0.03
    )


def test_the_rig_holds_the_product_still_while_the_fingers_turn(cell, product) -> None:
    """The pads slide over it in every settled stroke (a steady torque, its sign the stroke's)."""
    backend = SimBackend.from_cell(cell, seed=0)
    record = calibrate_torque_on(backend, cell, product("P_B"), 0.8).record
    for k in (1, 2, 3, 4):
        tau = record.tau_n[record.phase == k]
        assert len(tau) > 20 and tau.std() < 0.1 * abs(tau.mean())
    assert record.tau_n[record.phase == 1].mean() * record.tau_n[record.phase == 2].mean() < 0


def test_the_shipped_cell_believes_the_torque_scale_its_rub_finds(cell, product) -> None:
    """As `shelfbot calibrate` writes μ and β_A back: the cell's value is what the rub reads, not
    the plant's torque gain (0.92) copied."""
    obj = product("P_B")
    mu = calibrate_on(SimBackend.from_cell(cell, seed=0), cell, obj).fit.mu
    found = calibrate_torque_on(SimBackend.from_cell(cell, seed=0), cell, obj, mu).fit.scale
    assert cell.tactile.torque_scale == pytest.approx(found, abs=0.01)
