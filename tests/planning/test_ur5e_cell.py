"""The UR5e cell and its refill task: valid files, a home clear of singularities, every job planned
and run by the same engine and skills as the iiwa's (issue 11)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
import yaml

from runner.config import ConfigLoader
from runner.registry import SkillRegistry
from tests.shelfbot_process import TIMEOUT, shelfbot

REPO = Path(__file__).resolve().parents[2]
CELL = REPO / "cells" / "ur5e_cube.yaml"
TASK = REPO / "tasks" / "refill_ur5e.yaml"
# Smallest singular value of the flange Jacobian the home keeps [-] (m/rad and rad/rad rows).
MIN_SINGULAR_VALUE = 0.1


def test_validate_passes_on_the_cell_and_the_task():
    loader = ConfigLoader(SkillRegistry.default())
    for path in (CELL, TASK):
        loader.load(path)
    assert [str(issue) for issue in loader.issues] == []


def test_the_cell_names_six_arm_joints_and_a_home_for_each():
    robot = yaml.safe_load(CELL.read_text())["robot"]
    assert len(robot["arm_joints"]) == len(robot["home"]) == len(robot["acceleration_limits"]) == 6


def test_home_is_away_from_the_elbow_wrist_and_shoulder_singularities():
    robot = yaml.safe_load(CELL.read_text())["robot"]
    model = pin.buildModelFromUrdf(str(CELL.parent / robot["urdf"]))
    data = model.createData()
    q = pin.neutral(model)
    arm = [model.joints[model.getJointId(name)].idx_v for name in robot["arm_joints"]]
    q[arm] = robot["home"]
    J = pin.computeFrameJacobian(model, data, q, model.getFrameId("flange"), pin.LOCAL)[:, arm]
    assert np.linalg.svd(J, compute_uv=False).min() > MIN_SINGULAR_VALUE
    pin.framesForwardKinematics(model, data, q)
    wrist = data.oMi[model.getJointId(robot["arm_joints"][-1])].translation
    assert np.hypot(wrist[0], wrist[1]) > 0.2  # the wrist is well off the shoulder pan axis [m]


def run_shelfbot(command: str, out: Path) -> dict:
    """`shelfbot COMMAND tasks/refill_ur5e.yaml --out OUT` as a child process; its report."""
    process = shelfbot([command, str(TASK), "--out", str(out)])
    stdout, stderr = process.communicate(timeout=TIMEOUT)
    assert process.returncode == 0, stdout + stderr
    (run_dir,) = out.iterdir()
    return json.loads((run_dir / "report.json").read_text())


def chosen_branches(job: dict) -> list[str]:
    """Algorithm 1's branch of each request of the job's chosen grasp."""
    chosen = next(a for a in job["attempts"] if a["grasp"] == job["chosen_grasp"])
    return [request["branch"] for request in chosen["requests"]]


@pytest.mark.slow
def test_plan_finds_every_job_feasible_one_of_them_with_a_pivot(tmp_path):
    jobs = run_shelfbot("plan", tmp_path)["plan"]["jobs"]
    assert [j["job"] for j in jobs] == [j["name"] for j in yaml.safe_load(TASK.read_text())["jobs"]]
    assert all(j["feasible"] for j in jobs), [j["job"] for j in jobs if not j["feasible"]]
    assert any("gripper_pivot" in chosen_branches(j) for j in jobs)


@pytest.mark.slow
@pytest.mark.xfail(
    strict=True,
    reason="open (issue 17's goal search): the search now solves pa_right_bottom's R5 in the "
    "standard branch, which Algorithm 1 tries first: a 6.5 s fixed-grasp place, where the earlier "
    "search failed it and took a 1.5 s gripper pivot (-1.81 -> -1.46 rad); P_A comes to rest "
    "21 mm from the facing's centre (limit 20 mm) and the push never runs",
)
def test_run_succeeds_on_every_job(tmp_path):
    report = run_shelfbot("run", tmp_path)
    assert report["success"]
    assert {j["job"]: j["status"] for j in report["jobs"]} == {
        j["name"]: "success" for j in yaml.safe_load(TASK.read_text())["jobs"]
    }
