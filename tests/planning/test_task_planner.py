"""Task and grasp planner (4.3): the chain (4.5) per grasp, failure reasons, selection, workers."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from runner.config.cell import CellConfig
from runner.config.object import ObjectConfig
from runner.config.task import TaskConfig
from runner.dry_run import summary
from runner.planning.cell_scene import fixture_boxes, held_object
from runner.planning.task_plan import object_poses
from runner.planning.task_planner import plan_task
from runner.world import Clearance, World
from tests.shipped import shipped_cell, shipped_robot

HOME = [0.0, 0.35, 0.0, -1.45, 0.0, 1.2, 0.0]
TOP = {"xyz": [0.0, 0.0, 0.115], "rpy": [-1.5707963, 1.5707963, 0.0]}
FRONT = {"xyz": [0.0, 0.0, 0.105], "rpy": [1.5707963, 0.0, 3.1415927]}


def grasp(name: str, pose: dict, pregrasp_xyz: list[float]) -> dict:
    return {
        "name": name,
        "pose": pose,
        "pregrasp": {
            "pose": {"xyz": pregrasp_xyz, "rpy": pose["rpy"]},
            "image": Path("unused.png"),
        },
    }


@pytest.fixture(scope="module")
def cell() -> CellConfig:
    shelf = {
        "type": "shelf",
        "name": "shelf",
        "pose": {"xyz": [0.3, -0.62, 0.0], "rpy": [0.0, 0.0, 1.5707963]},
        "size": [0.3, 0.66, 0.8],
        "layers": [
            {"name": "bottom", "height": 0.1, "facings": ["a", "b", "c"]},
            {"name": "top", "height": 0.45, "facings": ["a", "b", "c"]},
        ],
    }
    tray = {
        "type": "tray",
        "name": "tray",
        "pose": {"xyz": [0.84, 0.0, 0.0]},
        "size": [0.3, 0.4, 0.04],
    }
    table = {
        "type": "box",
        "name": "table",
        "pose": {"xyz": [0.3, 0.0, -0.75]},
        "size": [1.4, 1.4, 0.75],
    }
    robot = shipped_cell().robot.model_copy(update={"home": HOME})
    return CellConfig(kind="cell", name="test_cell", robot=robot, fixtures=[table, tray, shelf])


@pytest.fixture(scope="module")
def product() -> ObjectConfig:
    grasps = [
        grasp("beyond_reach", TOP, [0.0, 0.0, 1.5]),  # pre-grasp 1.5 m above the product
        grasp("front", FRONT, [0.15, 0.0, 0.105]),
        grasp("top", TOP, [0.0, 0.0, 0.265]),
    ]
    return ObjectConfig(
        kind="object",
        name="box_a",
        geometry={"type": "box", "size": [0.05, 0.07, 0.14]},
        mu=0.68,
        beta_A=2.5e5,
        com=[0.0, 0.0, 0.07],
        mass=0.12,
        grasps=grasps,
        sim={"mass": 0.12, "com": [0.0, 0.0, 0.07], "mu": 0.7, "beta_A": 2.6e5},
    )


def task(selection: str, seed: int = 0) -> TaskConfig:
    job = {
        "name": "to_top",
        "product": "box_a",
        "pick": {"xyz": [0.84, 0.0, 0.04], "rpy": [0.0, 0.0, 3.1415927]},
        "place": {"fixture": "shelf", "layer": "top", "facing": "b"},
    }
    return TaskConfig(
        kind="task",
        name="t",
        cell=Path("c.yaml"),
        pipeline=Path("p.yaml"),
        products=[Path(".")],
        planner={"selection": selection, "seed": seed},
        jobs=[job],
    )


def test_failed_grasp_says_which_request_failed_and_why_and_the_next_grasp_is_chosen(cell, product):
    plan = plan_task(task("first_feasible"), {"box_a": product}, cell, workers=1)
    job = plan.jobs[0]
    first = job.attempts[0]
    assert (first.grasp, first.failed_request, first.reason) == (
        "beyond_reach",
        "R1",
        "unreachable_pose",
    )
    assert job.chosen_grasp == job.attempts[1].grasp == "front"
    assert len(job.attempts) == 2  # first_feasible stops at the first grasp that plans through


def test_chain_plans_five_requests_and_the_lift_rises_straight_up(cell, product):
    plan = plan_task(task("first_feasible"), {"box_a": product}, cell, workers=1)
    chosen = plan.jobs[0].chosen
    assert [r.name for r in chosen.requests] == ["R1", "R2", "R3", "R4", "R5"]
    robot = shipped_robot()
    grasp_end = robot.T_world_grasp(chosen.requests[1].segments[-1].q_end)
    lift_end = robot.T_world_grasp(chosen.requests[2].segments[-1].q_end)
    assert np.allclose(lift_end[:3, 3] - grasp_end[:3, 3], [0.0, 0.0, 0.10], atol=1e-3)
    assert all(len(r.segments) in (1, 2) for r in chosen.requests)
    assert all(r.modalities == (0,) for r in chosen.requests[:3])  # R1-R3 never pivot (4.3)


def test_shortest_selection_plans_every_grasp_and_picks_the_shortest(cell, product):
    job = plan_task(task("shortest"), {"box_a": product}, cell, workers=1).jobs[0]
    assert len(job.attempts) == 3
    feasible = [a for a in job.attempts if a.feasible]
    assert job.chosen.length == min(a.length for a in feasible)


def test_worker_processes_plan_the_same_grasps_as_inline(cell, product):
    inline = plan_task(task("shortest"), {"box_a": product}, cell, workers=1).jobs[0]
    pooled = plan_task(task("shortest"), {"box_a": product}, cell, workers=2).jobs[0]
    assert [(a.grasp, a.feasible, a.failed_request) for a in pooled.attempts] == [
        (a.grasp, a.feasible, a.failed_request) for a in inline.attempts
    ]


def test_plan_is_json_serialisable_with_segments_and_modalities(cell, product):
    data = json.loads(
        json.dumps(plan_task(task("first_feasible"), {"box_a": product}, cell, workers=1).to_dict())
    )
    job = data["jobs"][0]
    chosen = next(a for a in job["attempts"] if a["grasp"] == job["chosen_grasp"])
    segment = chosen["requests"][0]["segments"][0]
    assert len(segment["q"][0]) == 7 and set(segment["modality_samples"]) <= {0, 1}


def test_object_follows_the_fingers_through_the_chosen_plan_and_summary_names_the_grasp(
    cell, product
):
    plan = plan_task(task("first_feasible"), {"box_a": product}, cell, workers=1)
    chosen = plan.jobs[0].chosen
    robot = shipped_robot()
    lift = chosen.requests[2].segments[-1]
    T_start = object_poses(robot, chosen.T_object_grasp, lift)[0]
    assert np.allclose(T_start[:3, 3], [0.84, 0.0, 0.04], atol=2e-3)  # picked where it stood
    place = chosen.requests[4].segments[-1]
    T_end = object_poses(robot, chosen.T_object_grasp, place)[-1]
    assert T_end[2, 3] == pytest.approx(0.45 + 0.01, abs=2e-3)  # on the top board, 1 cm hover
    assert "grasp 'front'" in summary(plan) and "R5" in summary(plan)


def _without_clocks(data):
    """A plan's dict without its wall-clock planning times."""
    if isinstance(data, dict):
        return {k: _without_clocks(v) for k, v in data.items() if k != "planning_time"}
    if isinstance(data, list):
        return [_without_clocks(v) for v in data]
    return data


def test_two_plans_of_the_same_seed_are_identical(cell, product):
    first, second = (
        plan_task(task("shortest", seed=5), {"box_a": product}, cell, workers=1) for _ in range(2)
    )
    assert _without_clocks(first.to_dict()) == _without_clocks(second.to_dict())


def test_transfer_moves_keep_the_clearance_and_the_place_reaches_the_board(cell, product):
    chosen = plan_task(task("first_feasible"), {"box_a": product}, cell, workers=1).jobs[0].chosen
    robot = shipped_robot()
    held = held_object(product, next(g for g in product.grasps if g.name == chosen.grasp))
    boxes = fixture_boxes(cell)
    clear = Clearance(robot=0.01, held_object=0.01)  # the task's default planner.clearance
    r4 = World(robot, boxes, held, clear)
    for segment in chosen.requests[3].segments:
        assert not any(
            r4.in_collision(robot.full_q(q, p, held.opening))
            for q, p in zip(segment.q, segment.pivot)
        )
    place = chosen.requests[4].segments[
        -1
    ]  # R5 keeps none: it ends 1 cm above the board (PLACE_HOVER)
    near = World(robot, boxes, held, Clearance(held_object=0.015))
    assert near.in_collision(robot.full_q(place.q_end, place.pivot_end, held.opening))
