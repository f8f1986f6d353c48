"""Faults are named, not crashes: each failure kind of a run, built by real means on the simulator."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from runner.config.task import StockItem
from runner.execution.product_stager import ProductStager
from runner.planning.task_planner import plan_task
from tests.execution.conftest import execute, variant, with_product


def _only(result):
    assert len(result.outcomes) == 1 and not result.success
    assert result.report.exists() and result.recording.exists()
    return result.outcomes[0]


def test_an_unreachable_pick_is_no_plan(shipped, registry, tmp_path) -> None:
    loaded = variant(shipped, "pb_left_top")
    far = loaded.task.jobs[0].model_copy(
        update={"pick": loaded.task.jobs[0].pick.model_copy(update={"xyz": [2.5, 0.0, 0.04]})}
    )
    loaded = variant(loaded, "pb_left_top", task=loaded.task.model_copy(update={"jobs": [far]}))
    plan = plan_task(loaded.task, loaded.products, loaded.cell)
    outcome = _only(execute(loaded, plan, tmp_path, registry))
    assert outcome.failure == "no_plan" and "unreachable" in outcome.message


def test_a_force_limit_too_low_for_the_weight_drops_the_object_with_its_cause(
    standing, registry, tmp_path
) -> None:
    """P_B weighs 2.45 N: two pads at 0.9 N with mu 0.8 carry 1.44 N, so the lift loses it."""
    loaded, plan = standing
    weak = loaded.cell.model_copy(
        update={
            "gripper": loaded.cell.gripper.model_copy(update={"max_force": 0.9, "min_force": 0.5})
        }
    )
    outcome = _only(execute(dataclasses.replace(loaded, cell=weak), plan, tmp_path, registry))
    assert outcome.failure == "object_dropped"
    assert outcome.details["cause"] in ("grasp_force_too_low", "left_pads")
    assert outcome.details["recovery"] == "none"  # nothing held any more: nothing to set down
    lift = next(s for s in outcome.stages if s["name"] == "lift")
    assert lift["status"] == "failed" and lift["start"] <= outcome.time <= lift["end"]


def test_an_under_estimated_mu_keeps_the_object_from_pivoting(pivoting, registry, tmp_path) -> None:
    """Section 4.1.1: mu 72 % too low makes f_nP = k_s f_t / mu too high for the gripper pivot."""
    loaded, plan = pivoting
    wrong = with_product(loaded, "P_A", mu=loaded.products["P_A"].mu * 0.28)
    outcome = _only(execute(wrong, plan, tmp_path, registry))
    assert outcome.failure == "pivot_not_happened"
    pivot = outcome.metrics["pivots"][0]
    assert pivot["observed"] < 0.5 * pivot["planned"]


def test_an_obstacle_the_plan_did_not_know_is_a_collision_during_execution(
    standing, registry, tmp_path
) -> None:
    """A product stands in the target facing at execution time only: placing P_B runs into it."""
    loaded, plan = standing
    blocked = loaded.task.model_copy(
        update={
            "stock": [StockItem(product="P_A", fixture="left_shelf", layer="top", facing="center")]
        }
    )
    outcome = _only(execute(dataclasses.replace(loaded, task=blocked), plan, tmp_path, registry))
    assert outcome.failure == "collision" and outcome.details["recovery"] == "set_down"
    assert (
        "the held P_B hits the stocked P_A (stock[0]) in facing 'center' of layer 'top' of shelf "
        "'left_shelf'"
    ) in outcome.message


@pytest.mark.parametrize("sideways", [-0.012, 0.012])
def test_a_product_off_its_rough_pose_within_the_approach_margin_is_centred_by_the_closing_pads(
    standing, registry, tmp_path, sideways
) -> None:
    """P_B 1.2 cm sideways of where the task says, inside the fingers' 1.5 cm approach margin: without
    visual servoing, the first pad to close slides it onto the grasp axis, and it lands centred
    sideways in its facing (dy). In depth (dx) it lands up to ~2 cm off: its true CoM lies 4 mm
    off the line the controller believes, so it swings ~0.08 rad in the loosening fingers before
    it lands, and where the sliding pad leaves it in depth is sensitive: starts 0.1 mm apart
    (-11.8 ... -12.2 mm) landed 11.9-15.4 mm off on be7aab5 and 12.2-16.4 mm with resting
    products asleep. (Off-facing placements: tests/execution/test_placement_verdict.py.)"""
    loaded, plan = standing
    error = np.eye(4)
    error[1, 3] = sideways
    result = execute(
        loaded, plan, tmp_path, registry, stager=ProductStager(loaded, {"pb_left_top": error})
    )
    outcome = result.outcomes[0]
    assert outcome.success, outcome.line()
    placement = outcome.metrics["stages"]["release"]["placement"]
    assert placement["target"] == "left_shelf/top/center" and abs(placement["dy"]) < 0.005
    assert placement["in_target"] and placement["offset"] < 0.02


def test_a_product_off_sideways_is_pushed_away_by_the_open_finger_and_the_grasp_fails(
    standing, registry, tmp_path
) -> None:
    """3 cm sideways, more than the fingers' 1.5 cm approach margin: one open finger meets its front face
    and pushes it back on the tray as the hand advances, the fingers close on nothing."""
    loaded, plan = standing
    error = np.eye(4)
    error[1, 3] = 0.03
    outcome = _only(
        execute(
            loaded, plan, tmp_path, registry, stager=ProductStager(loaded, {"pb_left_top": error})
        )
    )
    assert outcome.failure == "grasp_failed"


def test_closing_on_nothing_is_a_grasp_failure(standing, registry, tmp_path) -> None:
    loaded, plan = standing
    outcome = _only(execute(loaded, plan, tmp_path, registry, stager=lambda backend, job: None))
    assert outcome.failure == "grasp_failed"


def test_a_servo_asked_for_an_unreachable_tolerance_did_not_converge(
    shipped, standing, registry, tmp_path
) -> None:
    loaded, plan = standing
    stages = [
        s
        if s.skill != "visual_servo"
        else s.model_copy(
            update={"params": {**s.params, "tolerance": 1e-9, "runs": 1, "timeout": 0.3}}
        )
        for s in shipped.pipeline.stages
    ]
    with_servo = dataclasses.replace(
        loaded, pipeline=shipped.pipeline.model_copy(update={"stages": stages})
    )
    outcome = _only(execute(with_servo, plan, tmp_path, registry))
    assert outcome.failure in ("servo_not_converged", "too_few_keypoints")
    assert next(s for s in outcome.stages if s["skill"] == "visual_servo")["status"] == "failed"


def test_an_interrupted_run_still_writes_its_report_and_recording(
    standing, registry, tmp_path
) -> None:
    """Ctrl-C (KeyboardInterrupt) in the middle of a job: the job is marked, the files are written."""
    loaded, plan = standing

    def progress(line: str) -> None:
        if ": lift (" in line:
            raise KeyboardInterrupt

    result = execute(loaded, plan, tmp_path, registry, progress=progress)
    assert result.interrupted and result.outcomes[0].status == "interrupted"
    assert result.report.exists() and result.recording.stat().st_size > 0


def test_with_visual_servoing_the_same_misplaced_product_lands_in_its_facing(
    shipped, standing, registry, tmp_path
) -> None:
    """The counterpart of the off-facing failure (4.3.1): servoing finds where P_B really stands."""
    loaded, plan = standing
    with_servo = variant(shipped, "pb_left_top", skip=("push",))
    error = np.eye(4)
    error[1, 3] = 0.03
    result = execute(
        with_servo, plan, tmp_path, registry, stager=ProductStager(loaded, {"pb_left_top": error})
    )
    outcome = result.outcomes[0]
    assert outcome.success, outcome.line()
    assert outcome.metrics["object_pose_correction"][0] == pytest.approx(0.03, abs=0.005)
