"""The planner of 4.1 as a request a pipeline declares (`motion: vertical_object`): planned in the
chain after the lift, the product hangs vertical along it and the per-sample modality is the
0.01 rad/s switch of 4.1."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from runner.config import ConfigLoader
from runner.config.plan_request import PlanRequestConfig, chain_problems
from runner.planning.cell_scene import held_object
from runner.planning.plan_request import plan_requests
from runner.planning.task_planner import plan_task
from runner.planning.vertical_object_planner import SWITCH_THRESHOLD
from runner.registry import SkillRegistry
from runner.robot import PIVOT_FRAME, Robot, hanging_angle

REPO = Path(__file__).resolve().parents[2]
TRANSFER = PlanRequestConfig(name="RV", motion="vertical_object", to="place")


@pytest.fixture(scope="module")
def transfer():
    """P_B off the top left facing onto its tray spot (tasks/remove_expired.yaml): R1..R3 of the
    shipped shelf_to_tray, then one vertical_object request to the place."""
    loaded = ConfigLoader(SkillRegistry.default()).load_task(REPO / "tasks" / "remove_expired.yaml")
    job = loaded.task.jobs[1]
    task = loaded.task.model_copy(update={"jobs": [job]})
    requests = plan_requests([*loaded.pipeline.requests[:3], TRANSFER])
    [planned] = plan_task(task, loaded.products, loaded.cell, requests=requests).jobs
    return loaded, job, planned


def test_the_transfer_is_planned_by_the_4_1_planner_after_the_lift(transfer):
    _, _, planned = transfer
    assert planned.feasible
    assert [r.name for r in planned.chosen.requests] == ["R1", "R2", "R3", "RV"]
    assert planned.chosen.requests[-1].branch == "vertical_object"


def test_the_modality_switches_where_the_virtual_joint_turns_faster_than_0_01_rad_s(transfer):
    _, _, planned = transfer
    [segment] = planned.chosen.requests[-1].segments
    speed = np.abs(np.gradient(segment.pivot, segment.t))
    assert np.array_equal(segment.modality_samples, (speed > SWITCH_THRESHOLD).astype(int))
    assert segment.modality_samples.any() and np.ptp(segment.pivot) > 0.1  # it does pivot


def test_the_product_hangs_vertical_all_along_the_transfer(transfer):
    loaded, job, planned = transfer
    product = loaded.products[job.product]
    held = held_object(product, product.grasp(planned.chosen_grasp))
    robot = Robot.from_cell(loaded.cell)
    [segment] = planned.chosen.requests[-1].segments
    for i in range(0, len(segment.t), 10):
        q = robot.full_q(segment.q[i], segment.pivot[i], held.opening)
        R_world_grasp = robot.frame_pose(q, robot.grasp_frame)[:3, :3]
        hanging = hanging_angle(R_world_grasp, held.com_grasp0)
        assert abs(np.angle(np.exp(1j * (segment.pivot[i] - hanging)))) < 0.02, i
        T_object = robot.frame_pose(q, PIVOT_FRAME) @ held.T_grasp_object0
        assert T_object[2, 2] > np.cos(0.4)  # the product's z axis near vertical


def test_a_vertical_object_request_before_the_grasp_or_to_the_lift_is_refused():
    before = chain_problems([TRANSFER])
    assert [p.field for p in before] == ["to"] and "nothing is held yet" in before[0].message
    lift = PlanRequestConfig(name="RV", motion="vertical_object", to="lift")
    grasp = PlanRequestConfig(name="R2", motion="free", to="grasp")
    (problem,) = chain_problems([grasp, lift])
    assert "cannot go to the lift" in problem.message
