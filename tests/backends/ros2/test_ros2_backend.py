"""The ros2 backend against the simulator served over loopback DDS (a SimDriver in a thread):
state in, commands out, limits refused before sending, the watchdog, connect without a cell."""

from __future__ import annotations

import numpy as np
import pytest

from runner.backends.ros2.exceptions import LimitError, StreamsMissingError
from runner.backends.ros2.plugin import ros2_backend

pytestmark = pytest.mark.filterwarnings("ignore::pytest.PytestUnhandledThreadExceptionWarning")


def test_connect_reads_the_served_joint_state(backend, served, cell):
    js = backend.joint_state()
    assert js.names == tuple(cell.robot.arm_joints)
    np.testing.assert_allclose(js.position, cell.robot.home, atol=1e-6)
    assert backend.fault() is None


def test_a_position_set_point_moves_the_served_arm(backend, served, cell):
    q = np.asarray(cell.robot.home) + np.array([0.02, 0, 0, 0, 0, 0, 0])
    for _ in range(250):  # 0.5 s at 500 Hz
        backend.command_joint_positions(q)
        backend.advance(0.002)
    assert abs(served.driver.sim.joint_state().position[0] - q[0]) < 2e-3
    assert abs(backend.joint_state().position[0] - q[0]) < 2e-3


def test_a_set_point_outside_the_joint_limits_is_refused_before_it_is_sent(backend, served, cell):
    q = np.asarray(cell.robot.home, dtype=float)
    q[3] = 10.0
    with pytest.raises(LimitError, match="arm set-point"):
        backend.command_joint_positions(q)
    assert backend.arm.last is None  # nothing went out


def test_a_jump_larger_than_the_step_limit_is_refused(backend):
    q = backend.joint_state().position + 0.6
    with pytest.raises(LimitError, match="step"):
        backend.command_joint_positions(q)


def test_a_grasp_force_over_the_cell_limit_is_refused(backend, cell):
    with pytest.raises(LimitError, match="grasp force"):
        backend.command_grasp_force(cell.gripper.max_force * 2)


def test_the_gripper_velocity_reaches_the_served_fingers(backend, served):
    width = backend.gripper_state().width
    for _ in range(100):
        backend.command_gripper_velocity(-0.02)
        backend.advance(0.01)
    assert served.driver.sim.gripper_state().width < width - 0.01
    assert backend.gripper_state().width < width - 0.01


def test_rgbd_returns_a_fresh_served_frame(backend, cell):
    frame = backend.rgbd()
    assert frame.rgb.shape == (cell.camera.height, cell.camera.width, 3)
    assert frame.depth.dtype == np.float32 and np.any(frame.depth > 0)
    assert frame.intrinsics.fx == cell.camera.fx


def test_a_silent_driver_is_a_named_stale_stream_fault(backend, served):
    served.stop()
    backend.advance(0.5)
    fault = backend.fault()
    assert fault is not None and fault.kind.startswith("stale_")
    assert backend.fault() is fault  # latched


def test_connect_without_a_cell_names_the_silent_streams(cell):
    quick = cell.model_copy(
        update={
            "ros2": cell.ros2.model_copy(
                update={"watchdog": cell.ros2.watchdog.model_copy(update={"connect": 0.3})}
            )
        }
    )
    with pytest.raises(StreamsMissingError, match="joint_states") as error:
        ros2_backend(quick).connect()
    assert "tactile/left/wrench" in error.value.missing


def test_the_traffic_is_recorded_as_a_ros2_bag_rosbags_reads(cell, served, tmp_path):
    from rosbags.rosbag2 import Reader

    from runner.backends.ros2.bag_recorder import typestore

    b = ros2_backend(cell)
    b.record_into(tmp_path)
    b.connect()
    q = b.joint_state().position
    for _ in range(50):
        b.command_joint_positions(q)
        b.advance(0.002)
    b.command_grasp_force(2.0)
    b.rgbd()
    b.close()
    store, seen = typestore(), {}
    with Reader(tmp_path / "traffic") as bag:
        for connection, _, raw in bag.messages():
            seen.setdefault(connection.topic, store.deserialize_cdr(raw, connection.msgtype))
    assert list(seen["/joint_states"].name) == list(cell.robot.arm_joints)
    assert seen["/wsg_50/gripper_command"].max_effort == 2.0
    assert len(seen["/forward_position_controller/commands"].data) == len(q)
    assert seen["/camera/color/image_raw"].encoding == "rgb8"
    assert {"/tactile/left/wrench", "/tactile/right/wrench", "/clock"} <= set(seen)


def test_a_rounding_past_a_joint_limit_is_sent_on_the_limit(backend, cell):
    lower, _ = backend.limits
    q = backend.joint_state().position.copy()
    q[5] = lower[5] - 5e-4  # in the shipped run a timed path ends 5e-5 rad past joint 6's limit
    backend.arm.max_step = 10.0
    backend.command_joint_positions(q)
    assert backend.arm.last[1][5] == lower[5]


@pytest.mark.parametrize("text", ["abc", "-1", "233"])
def test_a_bad_ros_domain_id_is_named(cell, text):
    from runner.backends.ros2.exceptions import DomainIdError
    from runner.backends.ros2.plugin import with_domain

    with pytest.raises(DomainIdError, match=repr(text)):
        with_domain(cell, text)
