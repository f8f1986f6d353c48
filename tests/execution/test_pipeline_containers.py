"""Containers on the simulator, end to end: `shelfbot run` of a pipeline with a retry and a
fallback (tests/tasks/pipelines/fallback_and_retry.yaml) and the shipped refill pipeline with
its push stage deleted."""

from __future__ import annotations

import dataclasses
import json
import re
from pathlib import Path

import pytest
from typer.testing import CliRunner

from runner.cli import app
from runner.execution.task_run import run_task, summary

ROOT = Path(__file__).resolve().parents[2]


def run(task: Path, out: Path) -> tuple[int, str, dict]:
    """`shelfbot run task --out out`: exit code, output and the report."""
    result = CliRunner().invoke(app, ["run", str(task), "--out", str(out)])
    found = re.search(r"^report: (\S+)$", result.output, re.M)
    report = json.loads(Path(found.group(1)).read_text()) if found else {}
    return result.exit_code, result.output, report


def decision(job: dict, step: str) -> dict:
    [found] = [d for d in job["details"]["steps"] if d["step"] == step]
    return found


@pytest.mark.slow
def test_a_retry_and_a_fallback_decide_and_the_job_still_succeeds(tmp_path) -> None:
    code, output, report = run(ROOT / "tests" / "tasks" / "fallback_and_retry.yaml", tmp_path)
    assert code == 0, output
    [job] = report["jobs"]
    assert job["status"] == "success"
    retry = decision(job, "servo_until_close")
    assert retry["kind"] == "retry" and retry["chosen"].startswith("attempt ")
    attempts = int(retry["chosen"].split()[1])
    assert len(retry["rejected"]) == attempts - 1 <= 3
    assert all("servo_not_converged" in r["failure"] for r in retry["rejected"])
    fallback = decision(job, "refine_or_not")
    assert fallback["chosen"] == "as_is"
    [(tried, failure)] = [(r["tried"], r["failure"]) for r in fallback["rejected"]]
    assert tried == "refine" and "servo_not_converged" in failure
    ran = [s["name"] for s in job["stages"]]
    assert ran.count("servo") == attempts and ran.count("refine") == 1 and "as_is" in ran
    assert "refine_or_not (fallback): as_is, rejected refine: servo_not_converged" in output


@pytest.mark.slow
def test_the_refill_pipeline_without_its_push_stage_plans_and_runs_without_pushing(
    shipped, registry, tmp_path
) -> None:
    stages = [s for s in shipped.pipeline.stages if s.skill != "push"]
    assert len(stages) == len(shipped.pipeline.stages) - 1
    loaded = dataclasses.replace(
        shipped, pipeline=shipped.pipeline.model_copy(update={"stages": stages})
    )
    result = run_task(loaded, runs=tmp_path, registry=registry)
    assert result.success, summary(result)
    assert len(result.outcomes) == len(shipped.task.jobs)
    skills = {s["skill"] for o in result.outcomes for s in o.stages}
    assert "push" not in skills and {"release", "reconnect"} <= skills
