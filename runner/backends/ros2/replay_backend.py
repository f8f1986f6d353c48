"""`ReplayBackend`: a task's estimation and control re-run offline against a ros2 run's bag.

The bag (runner.backends.ros2.bag_timeline) is replayed in lock-step with the control loop:
the k-th arm set-point the replay is given stands for the k-th one the recorded run sent, and
what the replay reads (joint states, wrenches, the gripper, events) is what the recorded run had
received before its next set-point; the clock moves to the control deadline its loop kept on
`advance` (late ticks re-based as it re-based them) and to the moment it sent a set-point (the
work between ticks takes the time it took). The n-th `rgbd()` returns the n-th frame the recorded run used. The
clock is the recorded backend's clock (its /clock or wall time) [s]. Nothing moves: every command is
checked against the cell's limits as the ros2 backend checks it, then compared with the recorded
one (link_report: the largest deviation per command stream). Past the bag's end time goes on by
the durations asked for, the streams go stale, and the watchdog names them, as on a dead cell.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from runner.api.exceptions import BackendConnectionError
from runner.api.observations import (
    BackendEvent,
    BackendFault,
    FingerWrench,
    GripperState,
    JointState,
    RGBDImage,
)
from runner.backends.ros2 import command_limits
from runner.backends.ros2 import conversions as conv
from runner.backends.ros2.bag_timeline import BagTimeline, ros_topic
from runner.backends.ros2.command_deviation import CommandDeviation
from runner.backends.ros2.exceptions import BagError, StaleFrameError
from runner.backends.sim.tactile_sensor import T_grasp_tactile


def recorded_set_point(message, interface: str) -> np.ndarray | None:
    """The joint positions [rad] of a recorded arm command; None on the velocity interface."""
    if interface == "joint_trajectory":
        return np.asarray(message.points[-1].positions, dtype=float)
    if interface == "forward_position":
        return np.asarray(message.data, dtype=float)
    return None


class ReplayBackend:
    """The Backend protocol over a recorded bag: sensors from it, commands compared with it."""

    def __init__(self, cell, limits: tuple[np.ndarray, np.ndarray], bag: Path | None) -> None:
        self.cell, self.config = cell, cell.ros2
        self.joint_names: tuple[str, ...] = tuple(cell.robot.arm_joints)
        self.limits, self.bag = limits, bag
        arm = self.config.arm
        self.arm_topic = getattr(arm, arm.interface)
        self.deviation = CommandDeviation()
        self.timeline: BagTimeline | None = None
        self._fault: BackendFault | None = None
        self._steps = 0  # arm set-points replayed
        self._events: list[BackendEvent] = []
        self._events_at: int | None = None  # the bag index of the batch `_events` holds
        self._frames_from = 0  # the bag index after the last frame handed out
        self._frame: tuple | None = None  # its (rgb, depth, info) messages
        self.tolerance = 1.0 / self.config.control_rate  # a tick this late is re-based [s]

    # -- lifecycle ------------------------------------------------------------------------
    def record_into(self, folder: Path) -> None:
        """Nothing to record: the bag is the recording; link_report says how the replay went."""

    def connect(self) -> None:
        """Read the bag (BackendConnectionError naming it when it cannot be read)."""
        if self.bag is None:
            raise BackendConnectionError(
                "replay", "no bag: set SHELFBOT_REPLAY_BAG to a ros2 run's traffic/ folder"
            )
        try:
            self.timeline = BagTimeline(Path(self.bag), self.config.clock_topic)
        except BagError as exc:
            raise BackendConnectionError("replay", str(exc)) from exc
        first = self.timeline.following(self.arm_topic, 0)
        self.cursor = len(self.timeline) if first is None else first  # messages before it seen
        self.t0 = float(self.timeline.times[0])
        self._now = self._recorded_now()
        self._deadline = self.time()  # [s] the control loop's, kept as the recorded loop kept it
        self.joint_state()  # the bag's joint states name the cell's joints

    def close(self) -> None:
        """Halt (a hold set-point, as the ros2 backend sends one); the bag stays as it was."""
        if self.timeline is not None:
            self.stop()

    def stop(self) -> None:
        """The hold set-point of the ros2 backend's stop(): the measured arm position."""
        if self.timeline is not None:
            self._arm(self.joint_state().position)

    def fault(self) -> BackendFault | None:
        """The first input stream stale on the replayed clock (latched), None while all live."""
        if self._fault is None:
            for topic, timeout in self._watched():
                why = self._silence(topic, timeout)
                if why is not None:
                    kind = f"stale_{topic.strip('/').replace('/', '_')}"
                    self._fault = BackendFault(kind, why, self.time())
                    break
        return self._fault

    def _watched(self) -> list[tuple[str, float]]:
        c, w = self.config, self.config.watchdog
        wrench = [(t, w.wrench) for t in (c.tactile.left, c.tactile.right)]
        return [(c.arm.joint_states, w.joint_states), (c.gripper.joint_states, w.gripper), *wrench]

    def _silence(self, topic: str, timeout: float) -> str | None:
        """Why `topic` is stale now (its latest stamp older than `timeout` [s]), None if live."""
        latest = self._latest(topic)
        silent = self._now - (
            float("-inf") if latest is None else conv.seconds(latest.header.stamp)
        )
        if silent <= timeout:
            return None
        return f"no message on {topic} for {silent:.3f} s of the replay (watchdog {timeout:g} s)"

    # -- clock ----------------------------------------------------------------------------
    def time(self) -> float:
        """The recorded backend's clock at the replay's place in the bag [s]."""
        return self._now - self.t0

    def advance(self, duration: float) -> None:
        """Move to the next control deadline [s], as the recorded loop did (runner.backends.ros2.
        loop_clock: from the previous deadline, re-based when late); what is read then is what
        the recorded run had received before its next set-point (its reads after a tick polled
        each stream; after a late tick, a third of them under load, it did not wait at all)."""
        self._deadline += max(duration, 0.0)
        if self.time() - self._deadline > self.tolerance:  # the recorded tick was late too
            self._deadline = self.time()
        until = self.timeline.following(self.arm_topic, self.cursor)
        self.cursor = len(self.timeline) if until is None else until
        self._now = max(self._now, self.t0 + self._deadline)

    def _recorded_now(self) -> float:
        return float(self.timeline.times[max(self.cursor - 1, 0)])

    def _latest(self, topic: str):
        i = self.timeline.latest(topic, self.cursor)
        return None if i is None else self.timeline.message(i)

    def _stamp(self, message) -> float:
        return conv.seconds(message.header.stamp) - self.t0

    # -- arm ------------------------------------------------------------------------------
    def command_joint_positions(self, q: np.ndarray) -> None:
        """Arm set-point [rad] (n,): checked as the ros2 backend checks it, then compared."""
        self._arm(command_limits.arm_set_point(q, self.limits), self.config.arm.max_joint_step)

    def _arm(self, q: np.ndarray, max_step: float | None = None) -> None:
        """Move to where the recorded run sent its set-point (its time passes: the work between
        ticks), check the step from the arm measured there, compare, step past it."""
        i = self.timeline.following(self.arm_topic, self.cursor)
        self._steps += 1
        if i is not None:
            self.cursor = i
            self._now = max(self._now, self._recorded_now())
        if max_step is not None:
            command_limits.step(q, self.joint_state().position, max_step)
        if i is None:
            self.deviation.unmatched(self.arm_topic)
            return
        recorded = recorded_set_point(self.timeline.message(i), self.config.arm.interface)
        self.deviation.compare(self.arm_topic, q, recorded)
        self.cursor = i + 1

    def joint_state(self) -> JointState:
        """The latest arm joint state the recorded run had received here."""
        topic = self.config.arm.joint_states
        message = self._required(topic)
        return conv.arm_state(message, self.joint_names, topic, self._stamp(message))

    def _required(self, topic: str):
        message = self._latest(topic)
        if message is None:
            raise BackendConnectionError("replay", f"{self.bag}: nothing on {ros_topic(topic)}")
        return message

    # -- gripper --------------------------------------------------------------------------
    def command_grasp_force(self, f_n: float) -> None:
        """Grasp force set-point [N], checked, compared with the recorded GripperCommand."""
        f_n = command_limits.grasp_force(f_n, self.cell.gripper.max_force)
        recorded = self._latest(self.config.gripper.command)
        self.deviation.compare(
            self.config.gripper.command, f_n, None if recorded is None else recorded.max_effort
        )

    def command_gripper_velocity(self, velocity: float) -> None:
        """Finger opening rate [m/s], checked, compared with the recorded one."""
        velocity = command_limits.finger_speed(velocity)
        recorded = self._latest(self.config.gripper.velocity)
        self.deviation.compare(
            self.config.gripper.velocity, velocity, None if recorded is None else recorded.data
        )

    def gripper_state(self) -> GripperState:
        """Opening [m] and grasp force [N] from the recorded finger joint states."""
        message = self._required(self.config.gripper.joint_states)
        return conv.gripper_state(message, self._stamp(message))

    # -- fingers, camera, events ----------------------------------------------------------
    def finger_wrench(self, finger: str) -> FingerWrench:
        """The latest recorded sample of one tactile finger (its sensor frame)."""
        message = self._required(conv.finger_topic(self.config.tactile, finger))
        return conv.finger_wrench(message, self._stamp(message))

    def T_grasp_finger(self, finger: str) -> np.ndarray:
        """Sensor frame `tactile_<finger>` in the grasp frame at the measured opening. (4, 4)."""
        conv.finger_topic(self.config.tactile, finger)
        return T_grasp_tactile(finger, self.gripper_state().width)

    def rgbd(self) -> RGBDImage:
        """The frame the recorded run used here (colour, depth, info): the last one again while
        it is stamped at or after now (the ros2 backend hands out a frame taken after the call,
        and the bag holds each frame once), else the next one; StaleFrameError when no more."""
        if self._frame is None or conv.seconds(self._frame[0].header.stamp) < self._now:
            self._frame = self._next_frame()
        rgb, depth, info = self._frame
        return RGBDImage(
            conv.image_array(rgb),
            conv.image_array(depth),
            conv.intrinsics(info),
            rgb.header.frame_id,
            self._stamp(rgb),
        )

    def _next_frame(self) -> tuple:
        c = self.config.camera
        found = [self.timeline.following(t, self._frames_from) for t in (c.rgb, c.depth, c.info)]
        if None in found:
            self._now += c.timeout
            raise StaleFrameError(c.rgb, c.timeout)
        self._frames_from = max(found) + 1
        self.cursor = max(self.cursor, self._frames_from)
        self._now = max(self._now, self._recorded_now())
        return tuple(self.timeline.message(i) for i in found)

    def events(self) -> list[BackendEvent]:
        """The events the recorded cell had reported here (a simulated cell's JSON batch)."""
        i = self.timeline.latest(self.config.events, self.cursor)
        if i != self._events_at:  # a new batch (it holds every event so far)
            data = json.loads(self.timeline.message(i).data)
            self._events, self._events_at = [BackendEvent(**e) for e in data], i
        return list(self._events)

    def link_report(self) -> dict[str, object]:
        """For report.json: the bag, how far the replay got, each command stream's deviation."""
        timeline = self.timeline
        return {
            "bag": None if self.bag is None else str(self.bag),
            "steps": self._steps,
            "recorded_steps": None if timeline is None else timeline.count(self.arm_topic),
            "bag_ended": timeline is not None and self.cursor >= len(timeline),
            "commands": self.deviation.report(),
            "fault": None if self._fault is None else self._fault.kind,
        }
