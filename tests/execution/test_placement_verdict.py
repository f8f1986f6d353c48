"""The placement verdict reads a PlacementObservation; end to end the camera's, the truth beside."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest

from runner import strict_json
from runner.config.task import PlaceTarget
from runner.execution.exceptions import PlacedOffFacingFailure, PlacedTiltedFailure
from runner.execution.placement_inspection import CAMERA
from runner.execution.placement_observation import HELD, UNSEEN, not_resting, observed, target_area
from runner.execution.placement_verdict import TILT_TOLERANCE, placement_failure, push_failure
from runner.planning.task_planner import plan_task
from tests.execution.conftest import execute

CENTRE = PlaceTarget(fixture="left_shelf", layer="top", facing="center")


def leaning_back(area, tilt: float) -> np.ndarray:
    """T_world_object (4, 4) of the product at the target turned back by `tilt` [rad] about its back
    bottom edge (the top towards the back panel)."""
    depth, c, s = area.size[0], np.cos(tilt), np.sin(tilt)
    T = np.eye(4)
    T[:3, :3] = [[c, 0, -s], [0, 1, 0], [s, 0, c]]
    T[:3, 3] = [-depth / 2 + depth / 2 * c, 0.0, depth / 2 * s]
    return area.T_world_target @ T


def shifted(area, dx: float, dy: float) -> np.ndarray:
    """T_world_object (4, 4) upright at the target moved by (dx, dy) [m] in the target frame."""
    T = area.T_world_target.copy()
    T[:3, 3] += area.T_world_target[:3, :2] @ [dx, dy]
    return T


@pytest.fixture(scope="module")
def area(shipped):
    return target_area(shipped.cell, CENTRE, shipped.products["P_B"])


def test_an_upright_product_in_its_facing_passes_and_3_cm_beside_it_is_off_facing(area) -> None:
    assert placement_failure(observed(CAMERA, shifted(area, 0.004, 0.003), area), area, 1.0) is None
    failure = placement_failure(observed(CAMERA, shifted(area, 0.0, 0.03), area), area, 1.0)
    assert isinstance(failure, PlacedOffFacingFailure)
    assert "0.030 m from the centre" in failure.message
    assert failure.observation.in_area and failure.data["dy"] == pytest.approx(0.03)


@pytest.mark.parametrize("state", [HELD, UNSEEN])
def test_a_product_still_in_the_fingers_or_not_seen_is_off_facing(area, state) -> None:
    failure = placement_failure(not_resting(CAMERA, state), area, 2.0)
    assert isinstance(failure, PlacedOffFacingFailure) and failure.data["state"] == state
    written = json.loads(strict_json.dumps(failure.data))  # what the report says: no NaN, and why
    assert (
        written["offset"] is None and written["offset_reason"] == f"no pose: the product is {state}"
    )


@pytest.mark.parametrize(
    "tilt, asked, ok",
    [
        (0.0, 0.3, True),
        (0.52, -0.5, True),
        (0.52, 0.35, False),
        (1.5, 1.5, False),
        (0.3, 0.0, False),
    ],
)
def test_a_rest_is_what_was_asked_when_upright_or_leaning_within_the_tolerance_of_the_tilt(
    area, tilt, asked, ok
) -> None:
    asking = dataclasses.replace(area, asked_tilt=asked)
    failure = placement_failure(observed(CAMERA, leaning_back(area, tilt), asking), asking, 1.0)
    assert (failure is None) == ok and (ok or isinstance(failure, PlacedTiltedFailure))


def test_pushed_deeper_is_in_the_facing_and_pushed_through_the_side_is_not(area) -> None:
    before = observed(CAMERA, area.T_world_target, area)
    deeper = observed(CAMERA, shifted(area, -0.03, 0.0), area, before=before)
    assert push_failure(deeper, area, 1.0) is None and deeper.moved == pytest.approx(0.03)
    sideways = observed(CAMERA, shifted(area, -0.03, area.half_width), area, before=before)
    assert isinstance(push_failure(sideways, area, 1.0), PlacedOffFacingFailure)


def tilted(loaded, tilt: float):
    """The standing P_B job with its place tilted by `tilt` [rad] about the grasp axis (4.4.3)."""
    job = loaded.task.jobs[0]
    jobs = [job.model_copy(update={"place": job.place.model_copy(update={"tilt": tilt})})]
    return dataclasses.replace(loaded, task=loaded.task.model_copy(update={"jobs": jobs}))


def test_p_b_let_go_leaning_back_by_half_a_radian_rests_on_the_back_panel_as_asked(
    standing, registry, tmp_path
) -> None:
    """Its CoM beyond the back bottom edge (tan 0.5 > 0.03 / 0.092), P_B falls back onto the back panel,
    9 cm behind it: its top edge meets it at asin(0.09 / 0.19) ~ 0.5 rad, the lean the job asked
    for.
    The camera sees it leaning as asked; the simulator's truth agrees."""
    loaded = tilted(standing[0], -0.5)
    outcome = execute(
        loaded, plan_task(loaded.task, loaded.products, loaded.cell), tmp_path, registry
    ).outcomes[0]
    assert outcome.success, outcome.line()
    placement = outcome.metrics["stages"]["release"]["placement"]
    assert placement["state"] == "leaning" and placement["source"] == "camera"
    assert abs(placement["tilt"] - 0.5) <= TILT_TOLERANCE and placement["in_target"]
    record = outcome.to_dict()["inspections"][0]
    assert record["ground_truth"]["leaning_on"] == "left_shelf/back"
    assert record["verdict_matches_truth"]


@pytest.mark.xfail(
    strict=True,
    reason="issue 13: on the cell's silicone pad (sim: block, 0.7 N m/rad) P_B set down tilted "
    "0.35 rad comes to rest upright, with its true CoM on the line too; open on the controller "
    "side (hold the lean through the set-down)",
)
def test_p_b_let_go_tilted_0_35_rad_falls_back_to_the_panel_and_is_reported_tilted(
    standing, registry, tmp_path
) -> None:
    """0.35 rad is past its footprint too: nothing holds it there, it rests on the panel at ~0.5 rad."""
    loaded = tilted(standing[0], -0.35)
    outcome = execute(
        loaded, plan_task(loaded.task, loaded.products, loaded.cell), tmp_path, registry
    ).outcomes[0]
    assert outcome.failure == "placed_tilted", outcome.line()
    assert outcome.details["state"] == "leaning" and outcome.details["tilt"] - 0.35 > TILT_TOLERANCE
    assert "asked 0.35 rad" in outcome.message and outcome.verdict_matches_truth
