"""The simulator's clock: rates of the parts, and the double steps it takes while the object creeps."""

from __future__ import annotations

import numpy as np
import pytest

from runner.backends.sim.contact_patch import PadParams
from runner.backends.sim.gripper import GripperParams
from runner.backends.sim.simulator import SimParams, Simulator
from runner.backends.sim.tactile_sensor import TactileParams
from tests.backends.conftest import R_WORLD_GRASP_VERTICAL_PLANE as R_VERTICAL


def ramp_down(block, adaptive: bool) -> Simulator:
    """Hold at 9 N, then command 4 N: the block sticks, pivots, stops."""
    sim = Simulator(
        PadParams(),
        GripperParams(),
        TactileParams(),
        SimParams(adaptive=adaptive),
        R_world_grasp=R_VERTICAL,
    )
    sim.attach(block, f_n=9.0)
    sim.advance(0.5)
    sim.command_grasp_force(4.0)
    sim.advance(1.5)
    return sim


def test_double_steps_while_creeping_do_not_change_the_pivot(block) -> None:
    fixed, adaptive = ramp_down(block, False), ramp_down(block, True)
    assert adaptive.object.theta == pytest.approx(fixed.object.theta, rel=0.02)
    assert abs(fixed.object.theta) > 0.3


def test_tactile_samples_come_at_500_hz(block) -> None:
    sim = Simulator(PadParams(), GripperParams(), TactileParams(), R_world_grasp=R_VERTICAL)
    sim.attach(block, f_n=6.0)
    stamps = []
    for _ in range(10):
        sim.advance(0.001)
        stamps.append(sim.finger_wrench("left").timestamp)
    assert np.allclose(np.unique(stamps)[1:] - np.unique(stamps)[:-1], 0.002)


def test_weight_along_the_grasp_axis_loads_the_lower_pad(block) -> None:
    """Grasp axis vertical: the object rests on the lower (right, -z_grasp) pad by its weight."""
    sim = Simulator(PadParams(), GripperParams(), TactileParams(), R_world_grasp=np.eye(3))
    sim.attach(block, f_n=6.0)
    sim.advance(0.2)
    upper, lower = sim.object.field.f_n
    assert lower - upper == pytest.approx(block.mass * 9.81, rel=1e-2)
    assert 0.5 * (upper + lower) == pytest.approx(sim.gripper.f_n)
    readings = [sim.finger_wrench(f).f_n for f in ("left", "right")]
    assert readings[1] - readings[0] == pytest.approx(block.mass * 9.81, abs=0.1)
