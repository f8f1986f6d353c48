"""`plan` / `run --dry-run` on the shipped task: real planner, real collision checks, real files."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from runner.config import ConfigLoader
from runner.dry_run import dry_run, summary
from runner.registry import SkillRegistry
from tests.recording_reader import ReadRecording

REPO = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def planned(tmp_path_factory):
    loaded = ConfigLoader(SkillRegistry.default()).load_task(REPO / "tasks" / "refill.yaml")
    return loaded, dry_run(loaded, runs=tmp_path_factory.mktemp("runs"))


def test_dry_run_writes_report_and_recording_into_a_fresh_run_folder(planned):
    _, result = planned
    assert result.report.parent == result.run_dir == result.recording.parent
    report = json.loads(result.report.read_text())
    assert report["kind"] == "dry_run" and report["recording"] == "plan.rrd"
    assert result.recording.stat().st_size > 10_000


def test_report_holds_every_job_with_its_chosen_grasp_or_per_grasp_reasons(planned):
    loaded, result = planned
    jobs = json.loads(result.report.read_text())["plan"]["jobs"]
    assert [j["job"] for j in jobs] == [j.name for j in loaded.task.jobs]
    for job in jobs:
        if job["feasible"]:
            chosen = next(a for a in job["attempts"] if a["grasp"] == job["chosen_grasp"])
            assert [r["name"] for r in chosen["requests"]] == ["R1", "R2", "R3", "R4", "R5"]
        else:
            assert all(a["failed_request"] and a["reason"] for a in job["attempts"])


def test_summary_names_each_job_and_each_request(planned):
    loaded, result = planned
    text = summary(result.plan)
    for job in loaded.task.jobs:
        assert job.name in text
    assert "R5 pivot_aware to place [" in text


def test_report_and_summary_give_each_jobs_joint_margin_over_the_pose_spread(planned):
    loaded, result = planned
    report = json.loads(result.report.read_text())
    spread = {s["job"]: s for s in report["pose_spread"]}
    assert list(spread) == [j.name for j in loaded.task.jobs]
    required = loaded.task.planner.pose_uncertainty.joint_margin
    for entry in spread.values():
        reached = entry["reached"]
        assert reached or entry["joint"] in ("pre-grasp", "path"), entry
        assert not reached or entry["joint"] in loaded.cell.robot.arm_joints
        assert entry["required"] == required
        assert entry["holds"] == (entry["margin"] >= required), entry
    assert spread["pb_left_top"]["reached"]  # the left-shelf grasp re-planned onto another branch
    # a job keeping a chain that does not hold over the spread says so plainly
    text = summary(result.plan)
    assert text.count("pose spread: ") == len(loaded.task.jobs)
    unreached = [e for e in spread.values() if not e["reached"]]
    assert ("pose spread: NOT REACHED" in text) == bool(unreached)
    short = [e for e in spread.values() if e["reached"] and not e["holds"]]
    assert text.count(f"BELOW the required {required:.3f} rad") == len(short)


def test_plan_rrd_holds_each_requests_planned_paths_and_the_held_products_swept_poses(planned):
    loaded, result = planned
    recording = ReadRecording(result.recording)
    entities = recording.entities()
    for job in result.plan.jobs:
        for request in job.chosen.requests:
            trace = f"/world/paths/{job.job}/{request.name}/grasp_frame"
            assert recording.column(trace, "LineStrips3D:strips"), trace
        for held in ("R3", "R4", "R5"):  # in the fingers from the lift on (4.5)
            swept = recording.column(f"/world/paths/{job.job}/{held}/swept", "Boxes3D:centers")
            assert len(swept[0]) >= 2, (job.job, held)
        assert f"/world/paths/{job.job}/R1/swept" not in entities


def test_plan_rrd_ships_a_blueprint_and_animates_the_urdf_tree(planned):
    loaded, result = planned
    recording = ReadRecording(result.recording)
    views = recording.views()
    assert views["world"] == "3D" and views["series/pivot"] == "TimeSeries"
    joint = loaded.cell.robot.arm_joints[0]
    assert len(recording.column(f"/world/robot/joints/{joint}", "Transform3D:quaternion")) > 100
    assert np.nanmax(np.abs(recording.scalars("/series/pivot/planned"))) > 0.2


def test_report_summary_and_recording_show_the_pipelines_steps_and_requests(planned):
    loaded, result = planned
    outline = json.loads(result.report.read_text())["pipeline"]
    assert outline["name"] == loaded.pipeline.name
    assert outline["requests"] == ["R1", "R2", "R3", "R4", "R5"]
    plans = {s["name"]: s["plans"]["name"] for s in outline["steps"] if "plans" in s}
    assert plans == {
        "to_pregrasp": "R1",
        "approach": "R2",
        "lift": "R3",
        "to_preplace": "R4",
        "place": "R5",
    }
    assert [s["executes"] for s in outline["steps"] if "executes" in s] == ["R1", "R4", "R5"]
    text = summary(result.plan, loaded.pipeline)
    assert text.startswith("pipeline pick_and_place: plans R1, R2, R3, R4, R5")
    assert "to_preplace (reconnect) plans R4: pivot_aware to the preplace" in text
    logged = ReadRecording(result.recording).column("/log/stages", "TextLog:text")
    assert any(row[0].startswith("pipeline pick_and_place") for row in logged)
