"""`shelfbot run`: plan, execute on the simulator with the grasp controller in the loop, report, record."""

from __future__ import annotations

import ast
import dataclasses
import json
import shutil

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from runner.cli import app
from runner.config.pipeline import Stage
from runner.execution.exceptions import NotExecutableError
from runner.planning.segment import PIVOTING
from tests.execution.conftest import ROOT, execute


def test_the_runner_never_imports_a_friction_law() -> None:
    """DESIGN: runner/ knows no friction law; the controller lives in skills/ behind GraspController."""
    offenders = []
    for path in (ROOT / "runner").rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            names = (
                [a.name for a in node.names]
                if isinstance(node, ast.Import)
                else ([node.module or ""] if isinstance(node, ast.ImportFrom) else [])
            )
            offenders += [
                f"{path.relative_to(ROOT)}: {n}" for n in names if n.startswith("skills.contact")
            ]
    assert offenders == []


def test_a_gripper_pivot_is_executed_in_the_pivoting_modality_and_the_object_ends_hanging(
    pivoting, registry, tmp_path
) -> None:
    """P_A (4.4.1): the modality of each planned segment reaches the controller while it plays; the
    object ends hanging within half the planned turn and is placed in its facing."""
    loaded, plan = pivoting
    result = execute(loaded, plan, tmp_path, registry)
    outcome = result.outcomes[0]
    assert outcome.success, outcome.line()
    pivot = outcome.metrics["pivots"][0]
    assert pivot["segment"] == "gripper_pivot" and pivot["angle_error"] < 0.5 * pivot["planned"]
    report = json.loads(result.report.read_text())
    assert report["jobs"][0]["status"] == "success" and report["clocks"]["sim_time"] > 0
    r4 = next(r for r in plan.jobs[0].chosen.requests if r.name == "R4")
    assert [s.modality for s in r4.segments] == [PIVOTING, 0]


@pytest.mark.slow
def test_the_shipped_task_runs_end_to_end_and_every_job_succeeds(shipped_run) -> None:
    """The README's command on tasks/refill.yaml: exit code 0, report and recording written."""
    assert shipped_run.exit_code == 0, shipped_run.output
    folder = shipped_run.folder
    report = json.loads((folder / "report.json").read_text())
    assert report["success"] and all(j["status"] == "success" for j in report["jobs"])
    assert len(report["jobs"]) == 4 and (folder / "run.rrd").stat().st_size > 0
    assert np.isfinite(report["clocks"]["real_time_factor"])


def test_a_failed_job_makes_shelfbot_run_exit_with_1(tmp_path, monkeypatch) -> None:
    """A copy of the project whose only job picks out of reach: no plan, exit code 1, report written."""
    for folder in ("cells", "objects", "tasks"):
        shutil.copytree(ROOT / folder, tmp_path / folder)
    task = tmp_path / "tasks" / "refill.yaml"
    content = yaml.safe_load(task.read_text(encoding="utf-8"))
    content["jobs"] = [
        dict(content["jobs"][0], pick={"xyz": [2.5, 0.08, 0.04], "rpy": [0, 0, 3.1415927]})
    ]
    task.write_text(yaml.safe_dump(content), encoding="utf-8")
    monkeypatch.chdir(tmp_path)
    result = CliRunner().invoke(app, ["run", str(task)])
    assert result.exit_code == 1, result.output
    assert "FAILED no_plan" in result.output
    report = json.loads(next((tmp_path / "runs").glob("*/report.json")).read_text())
    assert report["jobs"][0]["failure"] == "no_plan" and not report["success"]


def test_a_pipeline_without_the_reconnection_says_which_stage_is_missing(
    standing, registry, tmp_path
) -> None:
    """The pipeline is YAML: dropping `reconnect` leaves R5 to start where the lift ended, off its plan."""
    loaded, plan = standing
    stages = [s for s in loaded.pipeline.stages if s.skill != "reconnect"]
    dropped = dataclasses.replace(
        loaded, pipeline=loaded.pipeline.model_copy(update={"stages": stages})
    )
    outcome = execute(dropped, plan, tmp_path, registry).outcomes[0]
    assert outcome.failure == "execution_error" and "reconnect" in outcome.message
    assert [s["name"] for s in outcome.stages][-1] == "place"


def test_a_stage_whose_skill_cannot_execute_is_refused_before_anything_moves(
    standing, registry, tmp_path
) -> None:
    loaded, plan = standing
    odd = Stage(name="odd", skill="pivot_move", params={"request": "R4"})
    pipeline = loaded.pipeline.model_copy(update={"stages": [*loaded.pipeline.stages, odd]})
    with pytest.raises(NotExecutableError, match="pivot_move"):
        execute(dataclasses.replace(loaded, pipeline=pipeline), plan, tmp_path, registry)
    assert next(tmp_path.glob("*/report.json")).exists()
