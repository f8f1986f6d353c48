"""The reach reject (runner.planning.ik.out_of_reach) changes no plan: it only skips futile IK."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from runner.config.loader import ConfigLoader
from runner.planning import ik
from runner.planning.cell_scene import fixture_boxes, stock_boxes
from runner.planning.task_plan import JobPlan
from runner.planning.task_planner import plan_job
from runner.registry import SkillRegistry

REFILL = Path(__file__).resolve().parents[2] / "tasks" / "refill.yaml"


def planned(job_name: str, seed: int) -> JobPlan:
    """The job of the shipped task planned with every grasp (selection 'shortest')."""
    loaded = ConfigLoader(SkillRegistry.default()).load_task(REFILL)
    task, cell, library = loaded.task, loaded.cell, loaded.products
    planner = task.planner.model_copy(update={"seed": seed, "selection": "shortest"})
    job = next(j for j in task.jobs if j.name == job_name)
    obstacles = fixture_boxes(cell) + stock_boxes(cell, task.stock, library)
    return plan_job(
        task.model_copy(update={"planner": planner}), job, library[job.product], cell, obstacles
    )


def test_the_top_grasp_out_of_reach_is_rejected_and_every_plan_stays_bit_identical(monkeypatch):
    rejected = []
    check = ik.out_of_reach
    monkeypatch.setattr(ik, "out_of_reach", lambda *a: rejected.append(check(*a)) or rejected[-1])
    fast = planned("tea_right_top", 3)
    monkeypatch.setattr(ik, "out_of_reach", lambda *a: False)
    slow = planned("tea_right_top", 3)
    assert any(rejected) and fast.chosen_grasp == slow.chosen_grasp
    assert [(a.grasp, a.failed_request, a.reason) for a in fast.attempts] == [
        (a.grasp, a.failed_request, a.reason) for a in slow.attempts
    ]
    paths = lambda plan: [s.q for a in plan.attempts for r in a.requests for s in r.segments]  # noqa: E731
    assert all(np.array_equal(a, b) for a, b in zip(paths(fast), paths(slow), strict=True))
