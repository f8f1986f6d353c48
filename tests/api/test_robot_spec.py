"""RobotSpec: the cell's arm and hand by name, read from the config alone."""

from __future__ import annotations

import subprocess
import sys

from runner.api import RobotSpec
from runner.robot import Robot
from tests.shipped import SHIPPED_URDF, shipped_cell


def test_the_spec_carries_the_cells_names_in_their_order_and_the_pad():
    cell = shipped_cell()
    spec = RobotSpec.from_cell(cell)
    assert spec.arm_joints == tuple(cell.robot.arm_joints) and spec.n_arm == 7
    assert spec.arm_joints[0] == "iiwa_joint_1" and spec.arm_joints[-1] == "iiwa_joint_7"
    assert spec.finger_joints == ("wsg_finger_left_joint", "wsg_finger_right_joint")
    assert set(spec.pad_links) <= set(spec.hand_links)
    assert (spec.grasp_frame, spec.camera_frame) == (
        cell.robot.grasp_frame,
        cell.robot.camera_frame,
    )
    assert spec.pad_radius == cell.pad.radius
    assert len(spec.acceleration_limits) == spec.n_arm and spec.urdf == SHIPPED_URDF


def test_the_robot_indexes_its_arm_in_the_spec_order():
    spec = RobotSpec.from_cell(shipped_cell())
    reversed_arm = Robot.load(RobotSpec(**{**vars(spec), "arm_joints": spec.arm_joints[::-1]}))
    robot = Robot.load(spec)
    assert list(reversed_arm.index.arm) == list(robot.index.arm)[::-1]
    assert list(reversed_arm.lower) == list(robot.lower)[::-1]


def test_reading_a_spec_loads_neither_pinocchio_nor_the_config_package():
    code = (
        "import sys, runner.api.robot_spec; "
        "print(sorted(m for m in ('pinocchio', 'runner.config') if m in sys.modules))"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=60, check=True
    )
    assert out.stdout.strip() == "[]"
