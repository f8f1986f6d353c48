"""Done-when of issue 11, item 2: on every job of the shipped task the camera's placement verdict is
the simulator's ground truth, and the camera's estimate is within millimetres of the true pose."""

from __future__ import annotations

import json

import pytest

POSITION_ERROR = 0.003  # [m]
TILT_ERROR = 0.01  # [rad]


@pytest.mark.slow
def test_every_placement_verdict_of_the_shipped_task_matches_the_simulator_s_truth(
    shipped, shipped_run
) -> None:
    """Judged on the report of the README's run of the shipped task (one run for both tests)."""
    assert shipped_run.exit_code == 0, shipped_run.output
    jobs = json.loads((shipped_run.folder / "report.json").read_text())["jobs"]
    assert [j["job"] for j in jobs] == [j.name for j in shipped.task.jobs]
    for job in jobs:
        assert job["status"] == "success", job["message"]
        assert job["inspections"] and job["verdict_matches_truth"] is True, job["job"]
        for seen in job["inspections"]:
            assert seen["placement"]["source"] == "camera"
            assert seen["ground_truth"]["source"] == "ground_truth"
            assert seen["position_error"] < POSITION_ERROR and seen["tilt_error"] < TILT_ERROR, seen
