"""The planner of 4.1 declared by a pipeline and executed with the modality switch in the loop:
P_B carried off its shelf facing hanging vertical, turning in the fingers as planned."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
from typer.testing import CliRunner

from runner.cli import app

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.slow
def test_a_vertical_object_transfer_pivots_as_planned_and_places_upright(tmp_path) -> None:
    task = ROOT / "tests" / "tasks" / "vertical_transfer.yaml"
    result = CliRunner().invoke(app, ["run", str(task), "--out", str(tmp_path)])
    assert result.exit_code == 0, result.output
    found = re.search(r"^report: (\S+)$", result.output, re.M)
    [job] = json.loads(Path(found.group(1)).read_text())["jobs"]
    assert job["status"] == "success"
    [pivot] = [p for p in job["metrics"]["pivots"] if p["segment"] == "vertical_object"]
    assert pivot["planned"] > 0.2  # the hanging product turns in the fingers on the way
    assert pivot["angle_error"] < 0.1 * pivot["planned"] + 0.02  # and the plant follows it
    assert job["inspections"][-1]["ground_truth"]["state"] == "upright"
