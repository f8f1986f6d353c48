"""The WSG-50 as appendix C describes it: 50 Hz interface, 5 mm/s dead band, force from penetration."""

from __future__ import annotations

import pytest

from runner.backends.sim.contact_patch import PadParams, force_from_penetration
from runner.backends.sim.gripper import Gripper, GripperForceLoop, GripperParams

DT = 1e-3


def run(gripper: Gripper, seconds: float, thickness: float | None = None) -> None:
    for _ in range(round(seconds / DT)):
        gripper.step(DT, thickness)


def test_commands_under_5_mm_s_are_clipped_to_zero() -> None:
    g = Gripper(GripperParams(), PadParams(), width=0.08)
    g.command_velocity(-0.0049)
    run(g, 0.5)
    assert g.width == pytest.approx(0.08)
    g.command_velocity(-0.0051)
    run(g, 0.5)
    assert g.width < 0.08 - 0.002


def test_commands_reach_the_fingers_only_at_the_50_hz_ticks() -> None:
    g = Gripper(GripperParams(), PadParams(), width=0.08)
    run(g, 0.001)  # the first tick has passed
    g.command_velocity(-0.05)
    run(g, 0.015)  # before the next tick (20 ms period)
    assert g.width == pytest.approx(0.08)
    run(g, 0.01)
    assert g.width < 0.08


def test_pad_force_follows_penetration_through_b1_and_2_24() -> None:
    pad = PadParams()
    g = Gripper(GripperParams(), pad, width=0.0495)
    run(g, 0.01, thickness=0.05)
    assert g.f_n == pytest.approx(force_from_penetration(0.00025, pad))


def test_the_fingers_stall_at_the_maximum_force() -> None:
    g = Gripper(GripperParams(max_force=12.0), PadParams(), width=0.05)
    g.command_velocity(-0.05)
    run(g, 1.0, thickness=0.05)
    assert g.f_n == pytest.approx(12.0)


def test_force_loop_settles_within_the_dead_band_error() -> None:
    """Closed on the pad force, the loop stops once |error| * gain < 5 mm/s (the thesis' flaw)."""
    params = GripperParams()
    g, loop = Gripper(params, PadParams(), width=0.06), GripperForceLoop(params)
    for _ in range(2000):
        if g.tick_due(DT):
            g.command_velocity(loop.update(8.0, g.f_n))
        g.step(DT, 0.05)
    assert abs(g.f_n - 8.0) <= params.dead_band / params.force_gain + 0.05
    assert abs(g.velocity) < 1e-6
