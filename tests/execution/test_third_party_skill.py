"""A third party's skills, written against runner.api only and installed by entry point, run in a task.

The stage skill holds the product a while after the lift and reports what the fingers felt; the
motion-planning skill replaces Algorithm 1 and refuses every request, which the planner must hear:
a registry given to run_task is the one the task planner uses. Real planning and the real
executor, on the kinematic fake backend (tests/execution/fake_backend.py).
"""

from __future__ import annotations

import dataclasses
import importlib
import sys
import textwrap
from pathlib import Path

import pytest

from runner.config.pipeline import Stage
from runner.execution.job_outcome import SUCCESS
from runner.execution.task_run import run_task
from runner.registry import SkillRegistry
from skills.catalog import BUILTIN_SKILLS
from tests.execution.conftest import execute, variant
from tests.execution.fake_backend import FakeBackend
from tests.test_dependency_direction import _outside_contract, every_import

PLUGIN = '''
    """Acme's skills: a held pause and a planner that never moves."""

    from pydantic import BaseModel, Field

    from runner.api import FINGERS, MotionPlanningSkill, StageContext, StageResult, StageSkill, skill
    from runner.api.planning import PlanningError


    @skill("hold_still")
    class HoldStill(StageSkill):
        """Hold the arm still for `duration` and report the grasp force the pads feel."""

        class Params(BaseModel):
            duration: float = Field(default=0.2, gt=0, description="Hold time [s].")

        def run(self, ctx: StageContext) -> StageResult:
            start = ctx.time()
            ctx.hold(self.params.duration)
            f_n = min(ctx.finger_wrench(f).f_n for f in FINGERS)
            held = ctx.controller is not None
            return StageResult(f"held {ctx.time() - start:.2f} s", {
                "held_for": ctx.time() - start, "min_f_n": f_n, "controlled": held,
                "width": ctx.gripper_state().width, "product": ctx.product.name})


    class Refused(PlanningError):
        reason = "acme_refused"


    @skill("never_pivot", role="motion_planning")
    class NeverPivot(MotionPlanningSkill):
        """Refuse every pivot-aware request."""

        class Params(BaseModel):
            pass

        def plan(self, planner, q0, theta0, T_world_goal):
            raise Refused("acme's planner plans nothing")
'''


@pytest.fixture
def acme(tmp_path, monkeypatch) -> Path:
    """An installed distribution (a dist-info folder on sys.path) with two `shelfbot.skills` entry points."""
    module = tmp_path / "acme_skills.py"
    module.write_text(textwrap.dedent(PLUGIN))
    dist = tmp_path / "acme_skills-1.0.dist-info"
    dist.mkdir()
    (dist / "METADATA").write_text("Metadata-Version: 2.1\nName: acme-skills\nVersion: 1.0\n")
    (dist / "entry_points.txt").write_text(
        "[shelfbot.skills]\nhold_still = acme_skills:HoldStill\n"
        "never_pivot = acme_skills:NeverPivot\n"
    )
    monkeypatch.syspath_prepend(str(tmp_path))
    sys.modules.pop("acme_skills", None)
    return module


def test_the_plugin_imports_only_the_contract(acme):
    assert _outside_contract(every_import(acme)) == []


def test_a_third_party_stage_runs_in_the_pipeline_through_the_contract(acme, standing, tmp_path):
    loaded, plan = standing
    loaded = variant(loaded, "pb_left_top")
    registry = SkillRegistry.default()
    assert registry.get("hold_still").origin == "entry point hold_still = acme_skills:HoldStill"
    stages = list(loaded.pipeline.stages)
    after_lift = next(i for i, s in enumerate(stages) if s.name == "lift") + 1
    stages.insert(after_lift, Stage(name="pause", skill="hold_still", params={"duration": 0.3}))
    loaded = dataclasses.replace(
        loaded, pipeline=loaded.pipeline.model_copy(update={"stages": stages})
    )
    result = execute(
        loaded, plan, tmp_path, registry, backend_factory=lambda task: FakeBackend(task.cell)
    )
    outcome = result.outcomes[0]
    assert outcome.status == SUCCESS, outcome.message
    pause = next(s for s in outcome.stages if s["name"] == "pause")
    assert pause["status"] == "done" and pause["end"] - pause["start"] == pytest.approx(
        0.3, abs=0.01
    )
    metrics = outcome.metrics["stages"]["pause"]
    assert metrics["controlled"] is True and metrics["product"] == "P_B"
    assert metrics["min_f_n"] > 0.5 and metrics["held_for"] == pytest.approx(0.3, abs=0.01)


def test_the_registry_given_to_run_task_plans_the_pivot_aware_requests(acme, standing, tmp_path):
    """With the built-in planner this job plans (`standing`); with acme's alone, R4 is refused."""
    loaded, _ = standing
    registry = SkillRegistry()
    registry.register(
        importlib.import_module("acme_skills").NeverPivot, origin="entry point never_pivot"
    )
    for declaration in BUILTIN_SKILLS:
        if declaration.role == "stage":
            registry.declare(declaration)
    result = run_task(
        loaded,
        registry=registry,
        runs=tmp_path,
        workers=1,
        backend_factory=lambda task: FakeBackend(task.cell),
    )
    attempts = result.plan.jobs[0].attempts
    past_r3 = [a for a in attempts if a.failed_request not in ("R1", "R2", "R3")]
    assert past_r3 and {(a.failed_request, a.reason) for a in past_r3} == {("R4", "acme_refused")}
    assert result.outcomes[0].failure == "no_plan"
