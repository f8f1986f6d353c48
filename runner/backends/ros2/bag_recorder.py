"""The traffic of a ros2 run as a ROS 2 bag (MCAP, via rosbags): readable by ROS tools and rerun.

Every message the backend sends and every one it takes is written with its arrival time [ns,
wall clock] on its ROS topic ("/" + name) under its ROS type. Camera frames are written when the
run uses one (`rgbd()`), not at the camera's rate: a VGA RGB-D stream would be gigabytes.
"""

from __future__ import annotations

import time
from pathlib import Path

from rosbags.rosbag2 import StoragePlugin, Writer
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

BAG = "traffic"  # the bag folder's name in the run folder
GRIPPER_COMMAND = "control_msgs/msg/GripperCommand"
GRIPPER_COMMAND_DEF = "float64 position\nfloat64 max_effort\n"


def ros_type(message: object) -> str:
    """The ROS 2 type name of an IDL message ('sensor_msgs::msg::dds_::JointState_' ->
    'sensor_msgs/msg/JointState')."""
    package, _, _, name = type(message).__idl_typename__.replace(".", "::").split("::")
    return f"{package}/msg/{name.rstrip('_')}"


def typestore():
    """ROS 2 Humble's types plus control_msgs/GripperCommand."""
    store = get_typestore(Stores.ROS2_HUMBLE)
    store.register(get_types_from_msg(GRIPPER_COMMAND_DEF, GRIPPER_COMMAND))
    return store


class BagRecorder:
    """An open MCAP bag in `folder`/traffic; `record(topic, message)` appends one message."""

    def __init__(self, folder: Path) -> None:
        self.path = Path(folder) / BAG
        self._store = typestore()
        self._writer = Writer(self.path, version=8, storage_plugin=StoragePlugin.MCAP)
        self._writer.open()
        self._connections: dict[str, object] = {}
        self.count = 0

    def record(self, topic: str, message: object) -> None:
        """Write `message` (an IDL struct of runner.backends.ros2.messages) on ROS topic `topic`."""
        name = "/" + topic.lstrip("/")
        if name not in self._connections:
            self._connections[name] = self._writer.add_connection(
                name, ros_type(message), typestore=self._store
            )
        self._writer.write(self._connections[name], time.time_ns(), message.serialize())
        self.count += 1

    def close(self) -> None:
        """Finish the bag (its metadata.yaml)."""
        self._writer.close()
