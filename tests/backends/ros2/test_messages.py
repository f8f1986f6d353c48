"""The IDL messages are ROS 2's on the wire: rosbags' own ROS 2 types read their CDR back."""

from __future__ import annotations

import numpy as np
import pytest

from runner.api.observations import FingerWrench, Intrinsics
from runner.backends.ros2 import conversions as conv
from runner.backends.ros2 import messages as msg
from runner.backends.ros2.arm_command import trajectory
from runner.backends.ros2.bag_recorder import ros_type, typestore


def _samples():
    k = Intrinsics(615.0, 615.0, 320.0, 240.0, 8, 6)
    w = FingerWrench(np.array([0.1, -0.2, 3.0]), np.array([0.0, 0.01, -0.002]), "tactile_left", 0)
    return [
        conv.joint_state(12.25, ("a", "b"), np.array([0.5, -1.0]), np.zeros(2)),
        conv.wrench(3.5, w),
        conv.rgb_image(1.0, np.arange(6 * 8 * 3, dtype=np.uint8).reshape(6, 8, 3), "cam"),
        conv.depth_image(1.0, np.full((6, 8), 0.75, np.float32), "cam"),
        conv.camera_info(1.0, k, "cam"),
        trajectory(2.0, ("a", "b"), np.array([0.1, 0.2]), 0.002),
        msg.Float64MultiArray(data=[1.0, 2.0]),
        msg.GripperCommand(0.0, 4.5),
        msg.Float64(-0.01),
        msg.String("[]"),
    ]


@pytest.mark.parametrize("message", _samples(), ids=lambda m: type(m).__name__)
def test_rosbags_reads_each_message_as_its_ros2_type(message):
    store = typestore()
    decoded = store.deserialize_cdr(message.serialize(), ros_type(message))
    assert decoded.__msgtype__ == ros_type(message)
    assert store.serialize_cdr(decoded, ros_type(message)) == message.serialize()


def test_the_type_names_are_the_ros2_dds_names():
    assert msg.JointState.__idl_typename__.replace(".", "::") == (
        "sensor_msgs::msg::dds_::JointState_"
    )
    assert ros_type(msg.WrenchStamped()) == "geometry_msgs/msg/WrenchStamped"


def test_an_image_round_trips_through_cdr_as_bytes():
    depth = np.linspace(0.0, 2.0, 48, dtype=np.float32).reshape(6, 8)
    back = msg.Image.deserialize(conv.depth_image(0.0, depth, "cam").serialize())
    assert isinstance(back.data, bytes)
    np.testing.assert_array_equal(conv.image_array(back), depth)


def test_stamps_round_trip_to_the_nanosecond():
    t = 1734480000.123456789
    assert abs(conv.seconds(conv.stamp(t)) - t) < 1e-6
    assert conv.stamp(2.9999999999).nanosec <= 999_999_999
