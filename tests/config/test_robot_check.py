"""A cell's URDF is loaded by validate exactly as run loads it, and what the engine needs is checked."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from runner.config.robot_check import check_urdf, structure_issues
from runner.config.urdf_source import read_urdf
from runner.exceptions import RobotModelError
from runner.robot import ARM_JOINTS, DEFAULT_URDF, GRASP_FRAME, Robot, engine_gaps
from runner.validation_report import display_path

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


def test_the_shipped_arm_and_the_stand_in_have_every_name_the_engine_drives():
    for urdf in (DEFAULT_URDF, ARM7):
        assert not any(engine_gaps(Robot.load(urdf).standard))
        assert check_urdf(urdf).problems == []


def test_robot_load_names_every_missing_joint_instead_of_an_index_error():
    with pytest.raises(RobotModelError) as err:
        Robot.load(BAD_URDF / "renamed_joints.urdf")
    assert err.value.gaps.arm == list(ARM_JOINTS)
    assert err.value.gaps.fingers == [] and err.value.gaps.frames == []
    assert err.value.joints[:7] == [f"A{i}" for i in range(1, 8)]


def test_a_missing_grasp_frame_is_named_with_the_links_there(tmp_path: Path):
    urdf = variant(tmp_path, 'link name="grasp_frame"', 'link name="tcp"').read_text()
    (tmp_path / "v.urdf").write_text(urdf.replace('child link="grasp_frame"', 'child link="tcp"'))
    [problem] = check_urdf(tmp_path / "v.urdf").problems
    assert problem.startswith(f"v.urdf lacks the frame {GRASP_FRAME!r} the planner moves; "
                              "links: iiwa_link_0,")
    assert "tcp" in problem


def test_a_continuous_arm_joint_is_refused_for_its_two_coordinates(tmp_path: Path):
    urdf = variant(tmp_path, 'name="iiwa_joint_7" type="revolute"', 'name="iiwa_joint_7" type="continuous"')
    assert check_urdf(urdf).problems == [
        "joints iiwa_joint_7 of variant.urdf have more than one coordinate; "
        "the engine drives revolute arm joints and prismatic fingers"]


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
    proc = subprocess.run([sys.executable, "-m", "runner", "validate", str(cell)],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2
    assert proc.stderr.splitlines() == [
        f"{display_path(cell)}:7:9: robot.urdf: Pinocchio cannot load no_limit.urdf: Joint [iiwa_joint_2] "
        "is of type REVOLUTE but it does not specify limits; joint xml is not initialized correctly",
        "1 error(s) in 1 file(s)"]


def test_run_refuses_a_cell_with_renamed_joints_before_starting(tmp_path: Path):
    project = tmp_path / "p"
    shutil.copytree(PROJECT, project, ignore=shutil.ignore_patterns("bad"))
    shutil.copy(BAD_URDF / "renamed_joints.urdf", project / "cells" / "urdf")
    cell = project / "cells" / "cell.yaml"
    cell.write_text(cell.read_text().replace("urdf/arm7.urdf", "urdf/renamed_joints.urdf"))
    proc = subprocess.run([sys.executable, "-m", "runner", "run", "tasks/task.yaml"], cwd=project,
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2, proc.stderr
    assert proc.stderr.splitlines()[0].startswith(
        "cells/cell.yaml:4:9: robot.urdf: renamed_joints.urdf lacks the arm joints the engine drives: "
        "iiwa_joint_1,")
    assert "Traceback" not in proc.stderr + proc.stdout
    assert not (project / "runs").exists()
