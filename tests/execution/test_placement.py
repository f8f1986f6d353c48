"""Where a released product came to rest is judged from the simulator's own "place" event."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from runner.backends.sim.scene import Scene
from runner.backends.sim.sim_backend import SimBackend
from runner.config.fixture import BoxFixture
from runner.config.task import PlaceTarget
from runner.config.types import Pose
from runner.execution.exceptions import PlacedOffFacingFailure, PlacedTiltedFailure
from runner.execution.placement import TILT_TOLERANCE, facing_name, last_placement, placement_failure
from runner.planning.task_planner import plan_task
from tests.execution.conftest import execute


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
    failure = placement_failure(PlaceTarget(fixture="stand"), placement, backend.time())
    assert isinstance(failure, PlacedTiltedFailure) and failure.data["tilt"] > 0.15


def test_an_upright_product_beside_its_facing_is_off_facing() -> None:
    target = PlaceTarget(fixture="left_shelf", layer="top", facing="center")
    placement = {"upright": True, "tilt": 0.01, "facing": facing_name(target), "offset": 0.03, "on_facing": False}
    assert isinstance(placement_failure(target, placement, 1.0), PlacedOffFacingFailure)
    assert placement_failure(target, {**placement, "offset": 0.004, "on_facing": True}, 1.0) is None


@pytest.mark.parametrize("facing", ["right_shelf/top/left", None])
def test_no_place_event_at_all_is_off_facing(facing) -> None:
    shelf = PlaceTarget(fixture="right_shelf", layer="top", facing="left")
    target = shelf if facing else PlaceTarget(fixture="desk")
    assert isinstance(placement_failure(target, {}, 2.0), PlacedOffFacingFailure)


def test_a_product_released_away_from_any_facing_is_off_facing_not_a_crash() -> None:
    """The scene reports no facing and no offset when nothing is near: still a named failure."""
    target = PlaceTarget(fixture="left_shelf", layer="top", facing="center")
    placement = {"upright": True, "tilt": 0.0, "facing": None, "offset": None, "on_facing": False}
    failure = placement_failure(target, placement, 3.0)
    assert isinstance(failure, PlacedOffFacingFailure) and "nan m from the centre" in str(failure)


def tilted(loaded, tilt: float):
    """The standing P_B job with its place tilted by `tilt` [rad] about the grasp axis (4.4.3)."""
    job = loaded.task.jobs[0]
    jobs = [job.model_copy(update={"place": job.place.model_copy(update={"tilt": tilt})})]
    return dataclasses.replace(loaded, task=loaded.task.model_copy(update={"jobs": jobs}))


def test_p_b_let_go_leaning_back_by_half_a_radian_rests_on_the_back_panel_as_asked(standing, registry,
                                                                                   tmp_path) -> None:
    """Its CoM beyond the back bottom edge (tan 0.5 > 0.03 / 0.092), P_B falls back onto the back panel,
    9 cm behind it: its top edge meets it at asin(0.09 / 0.19) ~ 0.5 rad, the lean the job asked for."""
    loaded = tilted(standing[0], -0.5)
    outcome = execute(loaded, plan_task(loaded.task, loaded.products, loaded.cell), tmp_path, registry).outcomes[0]
    assert outcome.success, outcome.line()
    placement = outcome.metrics["stages"]["release"]["placement"]
    assert placement["state"] == "leaning" and placement["leaning_on"] == "left_shelf/back"
    assert abs(placement["tilt"] - 0.5) <= TILT_TOLERANCE and placement["on_facing"]


def test_p_b_let_go_tilted_0_35_rad_falls_back_to_the_panel_and_is_reported_tilted(standing, registry,
                                                                                 tmp_path) -> None:
    """0.35 rad is past its footprint too: nothing holds it there, it rests on the panel at ~0.5 rad."""
    loaded = tilted(standing[0], -0.35)
    outcome = execute(loaded, plan_task(loaded.task, loaded.products, loaded.cell), tmp_path, registry).outcomes[0]
    assert outcome.failure == "placed_tilted", outcome.line()
    assert outcome.details["state"] == "leaning" and outcome.details["tilt"] - 0.35 > TILT_TOLERANCE
    assert "asked 0.35 rad" in outcome.message


@pytest.mark.parametrize("state, tilt, asked, ok", [("upright", 0.0, 0.3, True), ("leaning", 0.52, -0.5, True),
                                                   ("leaning", 0.52, 0.35, False), ("fallen", 1.57, 1.5, False),
                                                   ("leaning", 0.3, 0.0, False)])
def test_a_rest_is_what_was_asked_when_upright_or_leaning_within_the_tolerance_of_the_tilt(state, tilt, asked,
                                                                                           ok) -> None:
    target = PlaceTarget(fixture="left_shelf", layer="top", facing="center", tilt=asked)
    placement = {"state": state, "tilt": tilt, "upright": state == "upright", "facing": facing_name(target),
                 "offset": 0.001, "on_facing": True}
    failure = placement_failure(target, placement, 1.0)
    assert (failure is None) == ok and (ok or isinstance(failure, PlacedTiltedFailure))
