"""A cell's URDF is loaded by validate exactly as run loads it, and what the engine needs is checked."""

from __future__ import annotations

import shutil
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import pytest

from runner.api import RobotSpec
from runner.config import ConfigLoader
from runner.config.issue_report import display_path
from runner.config.robot_check import check_urdf, structure_issues
from runner.config.urdf_source import read_urdf
from runner.exceptions import RobotModelError
from runner.registry import SkillRegistry
from runner.robot import Robot, engine_gaps
from tests.shipped import SHIPPED_URDF, shipped_spec

PROJECT = Path(__file__).parent / "project"
ARM7 = PROJECT / "cells" / "urdf" / "arm7.urdf"
BAD_URDF = PROJECT / "bad" / "urdf"


def variant(tmp_path: Path, old: str, new: str) -> Path:
    """The stand-in arm with one piece of text replaced."""
    text = ARM7.read_text()
    assert old in text
    path = tmp_path / "variant.urdf"
    path.write_text(text.replace(old, new))
    return path


def stand_in_spec(urdf: Path = ARM7) -> RobotSpec:
    """The test project's cell's spec, on `urdf`."""
    cell = ConfigLoader(SkillRegistry()).load(PROJECT / "cells" / "cell.yaml", "cell")
    return replace(RobotSpec.from_cell(cell), urdf=urdf)


def cell_issues(tmp_path: Path, urdf: Path, old: str = "", new: str = "") -> list[str]:
    """`validate`'s lines for the test project's cell on `urdf`, its text with `old` replaced."""
    if urdf.parent != tmp_path:
        shutil.copy(urdf, tmp_path)
    cell = tmp_path / "cell.yaml"
    text = (PROJECT / "cells" / "cell.yaml").read_text().replace("urdf/arm7.urdf", urdf.name)
    cell.write_text(text.replace(old, new))
    loader = ConfigLoader(SkillRegistry())
    assert loader.load(cell, "cell", root=tmp_path) is None
    return [f"{i.line}:{i.col}: {i.field}: {i.message}" for i in loader.issues]


def test_the_shipped_arm_and_the_stand_in_have_every_name_their_cells_give():
    for spec in (shipped_spec(), stand_in_spec()):
        assert not any(engine_gaps(Robot.load(spec).standard, spec))
        assert check_urdf(spec.urdf).problems == []
    assert shipped_spec().urdf == SHIPPED_URDF


def test_robot_load_names_every_missing_joint_instead_of_an_index_error():
    with pytest.raises(RobotModelError) as err:
        Robot.load(stand_in_spec(BAD_URDF / "renamed_joints.urdf"))
    assert err.value.gaps.arm == [f"iiwa_joint_{i}" for i in range(1, 8)]
    assert err.value.gaps.fingers == [] and err.value.gaps.frames == []
    assert err.value.joints[:7] == [f"A{i}" for i in range(1, 8)]


def test_robot_load_names_a_missing_grasp_frame(tmp_path: Path):
    urdf = variant(tmp_path, 'link name="grasp_frame"', 'link name="tcp"').read_text()
    (tmp_path / "v.urdf").write_text(urdf.replace('child link="grasp_frame"', 'child link="tcp"'))
    with pytest.raises(RobotModelError) as err:
        Robot.load(stand_in_spec(tmp_path / "v.urdf"))
    assert err.value.gaps.frames == ["grasp_frame"] and "tcp" in err.value.links


def test_a_continuous_arm_joint_is_refused_at_its_name_in_the_cell(tmp_path: Path):
    urdf = variant(
        tmp_path, 'name="iiwa_joint_7" type="revolute"', 'name="iiwa_joint_7" type="continuous"'
    )
    assert cell_issues(tmp_path, urdf) == [
        "8:44: robot.arm_joints[6]: joint 'iiwa_joint_7' of variant.urdf has more than one coordinate; "
        "the engine drives one-coordinate joints (revolute arm joints, prismatic fingers)"
    ]


def test_an_unknown_hand_link_is_located_with_a_suggestion_and_the_links_there(tmp_path: Path):
    [issue] = cell_issues(
        tmp_path, ARM7, "hand_links: [wsg_finger_left,", "hand_links: [wsg_finger_lft,"
    )
    assert issue.startswith(
        "10:16: robot.hand_links[0]: link 'wsg_finger_lft' is not in arm7.urdf "
        "(did you mean 'wsg_finger_left'?); links: iiwa_link_0, iiwa_link_1,"
    )


def test_a_joint_named_twice_is_refused_where_it_is_named(tmp_path: Path):
    [issue] = cell_issues(tmp_path, ARM7, "iiwa_joint_7]", "wsg_finger_left_joint]")
    assert issue == (
        "9:18: robot.finger_joints: wsg_finger_left_joint named twice "
        "(in arm_joints or finger_joints)"
    )


def test_acceleration_limits_need_one_value_per_arm_joint(tmp_path: Path):
    [issue] = cell_issues(
        tmp_path, ARM7, "acceleration_limits: [3.0, 3.0, ", "acceleration_limits: ["
    )
    assert issue == (
        "12:24: robot.acceleration_limits: has 5 values but the cell's arm_joints name 7 arm "
        "joints (iiwa_joint_1, iiwa_joint_2, iiwa_joint_3, iiwa_joint_4, iiwa_joint_5, "
        "iiwa_joint_6, iiwa_joint_7)"
    )


def test_a_link_defined_twice_is_located_at_its_second_definition(tmp_path: Path):
    twice = '  <link name="iiwa_link_2"/><link name="iiwa_link_2"/>'
    urdf = variant(tmp_path, '  <link name="iiwa_link_2"/>', twice)
    [issue] = structure_issues(read_urdf(urdf))
    assert (issue.line, issue.col, issue.field) == (8, 29, "link iiwa_link_2")
    assert issue.message == "defined twice; first at line 8"


def test_a_joint_without_a_child_is_located_at_the_joint(tmp_path: Path):
    urdf = variant(tmp_path, '<child link="iiwa_link_5"/>', "")
    [issue] = structure_issues(read_urdf(urdf))
    assert (issue.line, issue.col, issue.field) == (15, 3, "joint iiwa_joint_5")
    assert issue.message == "has no <child> link"


def test_validate_in_a_real_process_prints_only_the_report_not_the_parsers_noise():
    cell = PROJECT / "bad" / "urdf_rejected.yaml"
    proc = subprocess.run(
        [sys.executable, "-m", "runner", "validate", str(cell)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 2
    assert proc.stderr.splitlines() == [
        f"{display_path(cell)}:7:9: robot.urdf: Pinocchio cannot load no_limit.urdf: Joint [iiwa_joint_2] "
        "is of type REVOLUTE but it does not specify limits; joint xml is not initialized correctly",
        "1 error(s) in 1 file(s)",
    ]


def test_run_refuses_a_cell_with_renamed_joints_before_starting(tmp_path: Path):
    project = tmp_path / "p"
    shutil.copytree(PROJECT, project, ignore=shutil.ignore_patterns("bad"))
    shutil.copy(BAD_URDF / "renamed_joints.urdf", project / "cells" / "urdf")
    cell = project / "cells" / "cell.yaml"
    cell.write_text(cell.read_text().replace("urdf/arm7.urdf", "urdf/renamed_joints.urdf"))
    proc = subprocess.run(
        [sys.executable, "-m", "runner", "run", "tasks/task.yaml"],
        cwd=project,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 2, proc.stderr
    assert proc.stderr.splitlines()[0] == (
        "cells/cell.yaml:7:16: robot.arm_joints[0]: joint 'iiwa_joint_1' is not in renamed_joints.urdf; "
        "joints: A1, A2, A3, A4, A5, A6, A7, wsg_finger_left_joint, wsg_finger_right_joint"
    )
    assert "Traceback" not in proc.stderr + proc.stdout
    assert not (project / "runs").exists()
