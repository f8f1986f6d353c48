"""Planning tells each job as it starts and as it is planned: `plan` is never silent for long."""

from __future__ import annotations

import re
from pathlib import Path

from runner.config import ConfigLoader
from runner.planning.task_planner import plan_until_interrupted
from runner.registry import SkillRegistry

REPO = Path(__file__).resolve().parents[2]


def test_each_job_is_announced_before_and_after_its_planning():
    loaded = ConfigLoader(SkillRegistry.default()).load_task(REPO / "tests/tasks/two_jobs.yaml")
    task = loaded.task.model_copy(update={"jobs": loaded.task.jobs[:1]})  # P_B: the quick one
    said: list[str] = []
    plan, interruption = plan_until_interrupted(
        task, loaded.products, loaded.cell, workers=1, progress=said.append
    )
    assert interruption is None and plan.feasible
    assert said[0] == "planning job 1/1 pb_left_top (P_B, 2 grasp candidates) …"
    assert re.fullmatch(r"planned pb_left_top in \d+\.\d s: grasp 'front'", said[1]), said
    assert len(said) == 2
