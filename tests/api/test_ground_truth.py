"""The GroundTruth capability: the simulator has it, reports where a product really is and how it
rests; a backend without it reports no truth, and the verdict never depends on it."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from runner.api.backend import Backend
from runner.api.exceptions import UnknownFrameError
from runner.api.ground_truth import GroundTruth, ground_truth_of
from runner.backends.sim.sim_backend import SimBackend
from runner.config import ConfigLoader
from runner.config.task import PlaceTarget
from runner.execution.job_outcome import SUCCESS, JobOutcome
from runner.execution.placement_inspection import CAMERA
from runner.execution.placement_observation import observed, target_area
from runner.execution.placement_record import PLACE, Inspection, record_truth
from runner.registry import SkillRegistry

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def shipped():
    return ConfigLoader(SkillRegistry.default()).load_task(ROOT / "tasks" / "refill.yaml")


@pytest.fixture
def placed(shipped):
    """A simulator with P_B standing 1 cm off the centre of its facing, and that target's area."""
    backend = SimBackend.from_cell(shipped.cell)
    centre = PlaceTarget(fixture="left_shelf", layer="top", facing="center")
    area = target_area(shipped.cell, centre, shipped.products["P_B"])
    T = area.T_world_target.copy()
    T[:3, 3] += 0.01 * area.T_world_target[:3, 1]
    backend.add_product("pb", shipped.products["P_B"], T)
    return backend, area, T


def test_the_simulator_has_the_capability_and_reports_the_true_pose(placed) -> None:
    backend, _, T = placed
    assert isinstance(backend, GroundTruth) and ground_truth_of(backend) is backend
    assert np.array_equal(backend.true_product_pose("pb"), T)
    rest = backend.true_rest("pb")
    assert not rest.held and rest.state is None and np.array_equal(rest.T_world_object, T)


def test_an_unknown_product_lists_the_scene_s_products(placed) -> None:
    with pytest.raises(UnknownFrameError, match="'pa'.*valid names: pb"):
        placed[0].true_product_pose("pa")


def test_a_backend_without_the_capability_has_no_ground_truth() -> None:
    class Plain:  # the Backend protocol's shape only
        joint_names = ()

    assert ground_truth_of(Plain()) is None and not isinstance(Plain(), GroundTruth)
    assert not isinstance(Plain(), Backend)


def test_the_truth_is_recorded_beside_the_camera_s_verdict_never_instead_of_it(placed) -> None:
    """A camera that (say) saw the product 3 cm off keeps its verdict; the truth says 1 cm off."""
    backend, area, T = placed
    T_seen = T.copy()
    T_seen[:3, 3] += 0.02 * area.T_world_target[:3, 1]
    seen = observed(CAMERA, T_seen, area)
    inspections = [Inspection("release", PLACE, "pb", area, seen, "placed_off_facing")]
    record_truth(inspections, ground_truth_of(backend))
    record = inspections[0]
    assert record.verdict == "placed_off_facing" and record.truth_verdict == "success"
    assert record.matches_truth is False and record.truth.distance == pytest.approx(0.01)
    outcome = JobOutcome("j", "P_B", "front", SUCCESS, inspections=inspections).to_dict()
    assert outcome["verdict_matches_truth"] is False
    assert outcome["inspections"][0]["position_error"] == pytest.approx(0.02, abs=1e-5)
    without = [Inspection("release", PLACE, "pb", area, seen, "placed_off_facing")]
    record_truth(without, ground_truth_of(object()))
    untold = JobOutcome("j", "P_B", None, SUCCESS, inspections=without).to_dict()
    assert without[0].truth is None and untold["verdict_matches_truth"] is None
