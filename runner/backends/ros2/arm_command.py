"""The arm's command out, on the interface the cell's `ros2.arm.interface` names.

forward_position: std_msgs/Float64MultiArray of q [rad]; forward_velocity: Float64MultiArray
of q̇ [rad/s] = the set-point's change over the time since the last one, plus a pull back
onto it (VELOCITY_GAIN [1/s] times the measured error); joint_trajectory: a
trajectory_msgs/JointTrajectory with one point, q at one period ahead. The values are in the
cell's `arm_joints` order. A set-point more than `max_joint_step` [rad] from the measured
position is refused before it is sent.
"""

from __future__ import annotations

import numpy as np

from runner.backends.ros2 import command_limits
from runner.backends.ros2 import conversions as conv
from runner.backends.ros2 import messages as msg

VELOCITY_GAIN = 20.0  # [1/s]: the forward velocity interface's pull onto the set-point
MIN_PERIOD = 1e-3  # [s]: the shortest time a velocity is computed over


def trajectory(
    t: float, names: tuple[str, ...], q: np.ndarray, ahead: float
) -> msg.JointTrajectory:
    """One-point JointTrajectory reaching q [rad] `ahead` [s] from its stamp `t` [s]."""
    nanosec = int(round(ahead * 1e9))
    point = msg.JointTrajectoryPoint(
        positions=[float(x) for x in q],
        time_from_start=msg.Duration(nanosec // 1_000_000_000, nanosec % 1_000_000_000),
    )
    return msg.JointTrajectory(conv.header(t), list(names), [point])


def forward(values: np.ndarray) -> msg.Float64MultiArray:
    """Float64MultiArray of one value per joint."""
    return msg.Float64MultiArray(data=[float(x) for x in values])


class ArmCommand:
    """Streams arm set-points on one interface; `listeners(topic, message)` hear each one."""

    def __init__(self, topics, link, command_qos, names: tuple[str, ...]) -> None:
        self.interface, self.names = topics.interface, names
        self.topic = getattr(topics, topics.interface)
        datatype = (
            msg.JointTrajectory if self.interface == "joint_trajectory" else msg.Float64MultiArray
        )
        self.writer = link.writer(self.topic, datatype, command_qos)
        self.max_step = topics.max_joint_step
        self.last: tuple[float, np.ndarray] | None = None  # time [s], set-point [rad]
        self.listeners: list = []

    def send(self, q: np.ndarray, t: float, measured: np.ndarray | None = None) -> None:
        """Send set-point q [rad] at time t [s]; `measured` given, the step limit is checked."""
        if measured is not None:
            command_limits.step(q, measured, self.max_step)
        message = self._message(q, t, measured)
        self.writer.write(message)
        self.last = (t, np.array(q, dtype=float))
        for listener in self.listeners:
            listener(self.topic, message)

    def _message(self, q: np.ndarray, t: float, measured: np.ndarray | None):
        if self.interface == "forward_position":
            return forward(q)
        if self.interface == "joint_trajectory":
            ahead = MIN_PERIOD if self.last is None else max(t - self.last[0], MIN_PERIOD)
            return trajectory(t, self.names, q, ahead)
        return forward(self._velocity(q, t, measured))

    def _velocity(self, q: np.ndarray, t: float, measured: np.ndarray | None) -> np.ndarray:
        if self.last is None:
            return np.zeros_like(q)
        feed = (q - self.last[1]) / max(t - self.last[0], MIN_PERIOD)
        pull = 0.0 if measured is None else VELOCITY_GAIN * (q - measured)
        return feed + pull
