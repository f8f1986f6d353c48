"""A ros2 run's bag converts to a rerun recording that reads back: rerun's importer's joint
states, images and camera model, and the added wrench and gripper series, sample for sample."""

from __future__ import annotations

import numpy as np
import pytest
from rosbags.rosbag2 import Reader

from runner.backends.ros2.bag_conversion import bag_to_rrd
from runner.backends.ros2.bag_recorder import typestore
from runner.backends.ros2.exceptions import BagError
from runner.backends.ros2.plugin import ros2_backend
from tests.recording_reader import ReadRecording

pytestmark = pytest.mark.filterwarnings("ignore::pytest.PytestUnhandledThreadExceptionWarning")


@pytest.fixture
def bag(cell, served, tmp_path):
    """The bag of a short session on the served cell: held home, a grasp force, one frame."""
    b = ros2_backend(cell)
    b.record_into(tmp_path)
    b.connect()
    q = b.joint_state().position
    for _ in range(100):
        b.command_joint_positions(q)
        b.advance(0.002)
    b.command_grasp_force(2.0)
    b.advance(0.05)
    b.rgbd()
    b.close()
    return tmp_path / "traffic"


def _bag_messages(bag, topic: str) -> list:
    store = typestore()
    with Reader(bag) as reader:
        found = [c for c in reader.connections if c.topic == topic]
        return [store.deserialize_cdr(raw, c.msgtype) for c, _, raw in reader.messages(found)]


def test_the_joint_states_and_the_camera_come_through_rerun_s_importer(bag, cell, tmp_path):
    done = bag_to_rrd(bag, tmp_path / "bag.rrd")
    read = ReadRecording(done.rrd)
    names = read.column("/joint_states/position", "SeriesLines:names")[0]
    assert names == list(cell.robot.arm_joints)
    positions = read.column("/joint_states/position", "Scalars:scalars")
    assert len(positions) == len(_bag_messages(bag, "/joint_states"))
    np.testing.assert_allclose(positions[0], cell.robot.home, atol=1e-6)
    assert read.column("/camera/color/image_raw", "Image:buffer")
    assert read.column("/camera/aligned_depth_to_color/image_raw", "DepthImage:buffer")
    assert read.column("/camera/color/camera_info", "Pinhole:image_from_camera")


def test_the_wrenches_and_gripper_commands_are_added_as_series(bag, tmp_path):
    read = ReadRecording(bag_to_rrd(bag.parent, tmp_path / "bag.rrd").rrd)  # the run folder
    for finger in ("left", "right"):
        sent = _bag_messages(bag, f"/tactile/{finger}/wrench")
        force = np.array(read.column(f"/tactile/{finger}/wrench/force", "Scalars:scalars"))
        expected = [[m.wrench.force.x, m.wrench.force.y, m.wrench.force.z] for m in sent]
        np.testing.assert_allclose(force, expected)
    efforts = read.scalars("/wsg_50/gripper_command/max_effort")
    assert efforts[-1] == 2.0


def test_a_path_without_one_bag_is_a_named_error(tmp_path):
    with pytest.raises(BagError, match="0 .mcap"):
        bag_to_rrd(tmp_path, tmp_path / "out.rrd")
