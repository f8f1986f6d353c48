"""Where a released product came to rest is judged from the simulator's own "place" event."""

from __future__ import annotations

import numpy as np
import pytest

from runner.backends.sim.scene import Scene
from runner.backends.sim.sim_backend import SimBackend
from runner.config.fixture import BoxFixture
from runner.config.task import Target
from runner.config.types import Pose
from runner.execution.exceptions import PlacedOffFacingFailure, PlacedTiltedFailure
from runner.execution.placement import facing_name, last_placement, placement_failure


def _staged(shipped) -> SimBackend:
    """P_A upright on a stand with its 'top' grasp point at the home grasp frame."""
    cell, product = shipped.cell, shipped.products["P_A"]
    backend = SimBackend.from_cell(cell)
    T_world_object = np.eye(4)
    T_world_object[:3, 3] = backend.sim.arm.T_world_frame("grasp_frame")[:3, 3] - np.array([0.0, 0.0, 0.115])
    x, y, top = (float(v) for v in T_world_object[:3, 3])
    backend.scene = Scene([BoxFixture(type="box", name="stand", pose=Pose(xyz=[x, y, 0.0]), size=[0.2, 0.2, top])], [])
    backend.add_product("pa", product, T_world_object)
    return backend


def _move(backend: SimBackend, joint: int, delta: float) -> None:
    q = backend.sim.arm.q_set.copy()
    q[joint] += delta
    backend.command_joint_positions(q)
    backend.advance(1.5)


def test_a_product_released_tilted_falls_over_and_is_reported_tilted(shipped) -> None:
    """Held firmly, lifted, the wrist tilted by 0.5 rad, lowered and let go: the product does not stand."""
    backend = _staged(shipped)
    backend.command_grasp_force(8.0)
    backend.advance(1.0)
    _move(backend, 3, +0.15)
    _move(backend, 5, +0.5)
    _move(backend, 3, -0.12)
    since = backend.time()
    backend.command_gripper_velocity(0.05)
    backend.advance(0.5)
    placement = last_placement(backend.events(), since)
    failure = placement_failure(Target(fixture="stand"), placement, backend.time())
    assert isinstance(failure, PlacedTiltedFailure) and failure.data["tilt"] > 0.15


def test_an_upright_product_beside_its_facing_is_off_facing() -> None:
    target = Target(fixture="left_shelf", layer="top", facing="center")
    placement = {"upright": True, "tilt": 0.01, "facing": facing_name(target), "offset": 0.03, "on_facing": False}
    assert isinstance(placement_failure(target, placement, 1.0), PlacedOffFacingFailure)
    assert placement_failure(target, {**placement, "offset": 0.004, "on_facing": True}, 1.0) is None


@pytest.mark.parametrize("facing", ["right_shelf/top/left", None])
def test_no_place_event_at_all_is_off_facing(facing) -> None:
    target = Target(fixture="right_shelf", layer="top", facing="left") if facing else Target(fixture="desk")
    assert isinstance(placement_failure(target, {}, 2.0), PlacedOffFacingFailure)


def test_a_product_released_away_from_any_facing_is_off_facing_not_a_crash() -> None:
    """The scene reports no facing and no offset when nothing is near: still a named failure."""
    target = Target(fixture="left_shelf", layer="top", facing="center")
    placement = {"upright": True, "tilt": 0.0, "facing": None, "offset": None, "on_facing": False}
    failure = placement_failure(target, placement, 3.0)
    assert isinstance(failure, PlacedOffFacingFailure) and "nan m from the centre" in str(failure)
