"""The cell's `ros2:` block: defaults that match common drivers, bad input named file:line:col."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

from runner.config import ConfigLoader
from runner.config.ros2 import Ros2Config
from runner.registry import SkillRegistry

PROJECT = Path(__file__).parent / "project"
REPO = Path(__file__).resolve().parents[2]


def cell_with(tmp_path: Path, block: str) -> Path:
    """The test project's cell with `block` appended, beside a copy of its URDF folder."""
    shutil.copytree(PROJECT / "cells" / "urdf", tmp_path / "urdf")
    cell = tmp_path / "cell.yaml"
    cell.write_text((PROJECT / "cells" / "cell.yaml").read_text() + block)
    return cell


def issues(tmp_path: Path, block: str) -> list[str]:
    loader = ConfigLoader(SkillRegistry())
    assert loader.load(cell_with(tmp_path, block), "cell", root=tmp_path) is None
    return [f"{i.line}:{i.col}: {i.field}: {i.message}" for i in loader.issues]


def test_the_defaults_are_the_common_ros2_control_and_local_only():
    c = Ros2Config()
    assert c.arm.joint_states == "joint_states" and c.interface == "127.0.0.1"
    assert c.arm.forward_position == "forward_position_controller/commands"
    assert c.tactile.left != c.tactile.right and c.gripper.rate == 50.0


def test_a_cell_names_its_own_topics_and_interface(tmp_path):
    block = "ros2:\n  domain_id: 7\n  arm: {interface: joint_trajectory, joint_states: /lbr/js}\n"
    cell = ConfigLoader(SkillRegistry()).load(cell_with(tmp_path, block), "cell", root=tmp_path)
    assert cell.ros2.domain_id == 7 and cell.ros2.arm.interface == "joint_trajectory"
    assert cell.ros2.arm.joint_states == "/lbr/js"


def test_a_wrong_interface_and_an_unknown_key_are_named_with_their_line(tmp_path):
    text = (PROJECT / "cells" / "cell.yaml").read_text()
    line = text.count("\n") + 3
    found = issues(tmp_path, "ros2:\n  arm:\n    interface: effort\n  topcis: {}\n")
    assert any(f.startswith(f"{line}:") and "ros2.arm.interface" in f for f in found), found
    assert any("ros2.topcis" in f for f in found), found


def test_validate_prints_file_line_col_and_exits_2(tmp_path):
    cell = cell_with(tmp_path, "ros2:\n  domain_id: 999\n")
    done = subprocess.run(
        [sys.executable, "-m", "runner", "validate", str(cell), "--root", str(tmp_path)],
        cwd=REPO,
        capture_output=True,
        text=True,
        env={"PYTHONPATH": str(REPO), "PATH": "/usr/bin:/bin"},
    )
    assert done.returncode == 2, done.stdout + done.stderr
    assert f"{cell.name}:" in done.stdout + done.stderr
    assert "ros2.domain_id" in done.stdout + done.stderr
