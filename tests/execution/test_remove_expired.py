"""The second shipped job shape end to end: `shelfbot run tasks/remove_expired.yaml` takes each
product off its shelf facing and stands it on its own spot of the tray."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
from typer.testing import CliRunner

from runner.cli import app
from runner.execution.placement_observation import FACING_TOLERANCE

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.slow
def test_every_job_of_remove_expired_stands_its_product_on_its_tray_spot(tmp_path) -> None:
    task = ROOT / "tasks" / "remove_expired.yaml"
    result = CliRunner().invoke(app, ["run", str(task), "--out", str(tmp_path)])
    assert result.exit_code == 0, result.output
    found = re.search(r"^report: (\S+)$", result.output, re.M)
    report = json.loads(Path(found.group(1)).read_text())
    assert len(report["jobs"]) == 4 and all(j["status"] == "success" for j in report["jobs"])
    for job in report["jobs"]:
        skills = [s["skill"] for s in job["stages"]]
        assert "push" not in skills and "visual_servo" not in skills
        place = job["inspections"][-1]
        for seen in (place["placement"], place["ground_truth"]):  # the camera's and the truth
            assert seen["state"] == "upright" and seen["in_target"], job["job"]
            assert seen["offset"] < FACING_TOLERANCE, job["job"]  # from its own spot
        assert job["verdict_matches_truth"]
