"""`Ros2Backend`: the Backend protocol over a ROS 2 cell's topics (Cyclone DDS, no rclpy).

In: sensor_msgs/JointState of the arm and of the fingers, two geometry_msgs/WrenchStamped
tactile streams, sensor_msgs/Image (rgb8, 32FC1) + CameraInfo. Out: the arm set-point on the
cell's interface (`ros2.arm.interface`), the WSG-50 velocity (std_msgs/Float64 [m/s], re-sent
at `ros2.gripper.rate`) or a grasp force (control_msgs/GripperCommand). The clock is wall time
(runner.backends.ros2.loop_clock). Safety: every command is checked against the cell's limits
before it is sent (LimitError); a watchdog per input stream latches a fault naming the stale
stream; `stop()` holds the measured arm position and keeps a force set-point (never opens).
"""

from __future__ import annotations

import json
import time
from pathlib import Path

import numpy as np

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
from runner.backends.ros2 import messages as msg
from runner.backends.ros2.arm_command import ArmCommand
from runner.backends.ros2.bag_recorder import BagRecorder
from runner.backends.ros2.exceptions import StreamsMissingError
from runner.backends.ros2.input_stream import InputStream
from runner.backends.ros2.loop_clock import LoopClock
from runner.backends.ros2.participant import Participant, qos
from runner.backends.ros2.rgbd_stream import RgbdStream
from runner.backends.sim.tactile_sensor import T_grasp_tactile


class Ros2Backend:
    """A ROS 2 cell: arm, WSG-50, two tactile fingers, eye-in-hand RGB-D; wall clock."""

    def __init__(self, cell, limits: tuple[np.ndarray, np.ndarray]) -> None:
        self.cell, self.config = cell, cell.ros2
        self.joint_names: tuple[str, ...] = tuple(cell.robot.arm_joints)
        self.limits = limits  # arm lower, upper joint limits (n,) [rad]
        self.clock = LoopClock(tolerance=1.0 / self.config.control_rate)
        self.bag: BagRecorder | None = None
        self._record_into: Path | None = None
        self._link: Participant | None = None
        self._fault: BackendFault | None = None
        self._events: list[BackendEvent] = []
        self._gripper_command: object = msg.Float64(0.0)
        self._gripper_sent = float("-inf")
        self.inputs: dict[str, InputStream] = {}  # filled by connect()

    # -- lifecycle ------------------------------------------------------------------------
    def record_into(self, folder: Path) -> None:
        """Record the run's traffic as a ROS 2 bag in `folder` (the run folder) from connect()."""
        self._record_into = Path(folder)

    def connect(self) -> None:
        """Join the cell's DDS domain and wait for every input stream (StreamsMissingError)."""
        c = self.config
        link = self._link = Participant.of(c)
        sensor, command = (qos(q.reliability, q.depth) for q in (c.sensor_qos, c.command_qos))
        w = c.watchdog
        self.inputs = {
            c.arm.joint_states: InputStream(
                c.arm.joint_states,
                link.reader(c.arm.joint_states, msg.JointState, sensor),
                w.joint_states,
            ),
            c.gripper.joint_states: InputStream(
                c.gripper.joint_states,
                link.reader(c.gripper.joint_states, msg.JointState, sensor),
                w.gripper,
            ),
            **{
                t: InputStream(t, link.reader(t, msg.WrenchStamped, sensor), w.wrench)
                for t in (c.tactile.left, c.tactile.right)
            },
        }
        self.camera = RgbdStream(c.camera, link, sensor)
        self._clock_stream = InputStream(
            c.clock_topic, link.reader(c.clock_topic, msg.Clock, sensor), w.joint_states
        )
        self._event_stream = InputStream(
            c.events, link.reader(c.events, msg.String, qos("reliable", 100)), float("inf")
        )
        self.arm = ArmCommand(c.arm, link, command, self.joint_names)
        self._gripper_writers = {
            "velocity": link.writer(c.gripper.velocity, msg.Float64, command),
            "command": link.writer(c.gripper.command, msg.GripperCommand, command),
        }
        self._wait_for_inputs(w.connect)
        self.clock = self._clock_of(c.clock)
        if self._record_into is not None:
            self._start_bag(self._record_into)
        self.clock.start()

    def _clock_of(self, kind: str) -> LoopClock:
        """Wall time, or the cell's /clock ("auto": when it publishes one); a wait ends early on
        a fault (a stale stream: the /clock of a dead driver would never reach the deadline)."""
        tolerance, clock = 1.0 / self.config.control_rate, self._clock_stream
        faulted = lambda: self.fault() is not None  # noqa: E731
        if kind == "wall" or (kind == "auto" and clock.poll() is None):
            return LoopClock(tolerance, stalled=faulted)
        return LoopClock(tolerance, lambda: conv.seconds(clock.poll().clock), faulted)

    def _required(self) -> list[InputStream]:
        sim = [self._clock_stream] if self.config.clock == "sim" else []
        return [*self.inputs.values(), *sim]

    def _wait_for_inputs(self, timeout: float) -> None:
        clock = LoopClock(tolerance=float("inf"))
        while clock.now() < timeout:
            if all(s.poll() is not None for s in self._required()):
                time.sleep(0.05)  # a /clock published with the states has come too
                return
            clock.advance(0.01, lambda _: None)
        missing = [s.name for s in self._required() if s.latest is None]
        raise StreamsMissingError(missing, self.config.domain_id, timeout)

    def _start_bag(self, folder: Path) -> None:
        self.bag = BagRecorder(folder)
        for stream in [*self.inputs.values(), self._event_stream, self._clock_stream]:
            stream.listeners.append(self.bag.record)
        self.arm.listeners.append(self.bag.record)
        self.camera.recorder = self.bag.record

    def close(self) -> None:
        """Halt (the force held), finish the bag, leave the DDS domain."""
        if self._link is None:
            return
        self.stop()
        if self.bag is not None:
            self.bag.close()
        self._link = None

    def stop(self) -> None:
        """Hold the measured arm position; keep a grasp force set-point, else stop the fingers."""
        if self._link is None:
            return
        self.arm.send(self.joint_state().position, self.clock.now())
        if not isinstance(self._gripper_command, msg.GripperCommand):
            self._gripper_command = msg.Float64(0.0)
        self._send_gripper()

    def fault(self) -> BackendFault | None:
        """The first stale input stream (latched until close), None while all are alive."""
        for stream in self.inputs.values() if self._fault is None else ():
            why = self._silence(stream)
            if why is not None:
                kind = f"stale_{stream.name.strip('/').replace('/', '_')}"
                self._fault = BackendFault(kind, why, self.clock.now())
                break
        return self._fault

    def _silence(self, stream: InputStream) -> str | None:
        """Why `stream` is stale, None while it is alive: on the wall clock, silent longer than
        its watchdog; on a /clock, its latest stamp that far behind the clock, or silent on the
        wall longer than `watchdog.lost` (a dead simulator's clock stops too). The clock is read
        before the stream is polled: after this process stalled, DDS delivers the backlog in a
        burst, and a /clock read after the poll ran ahead of samples still on their way in (a
        refill job stopped on a 0.4 s "stale" joint state that came a moment later)."""
        now = self.clock.now()
        stream.poll()
        if self.clock.source is time.time:
            silent, limit, on = stream.age(), stream.timeout, "s"
        else:
            silent, limit, on = (
                now - self._stamp(stream.latest),
                stream.timeout,
                "s of /clock",
            )
            if stream.age() > max(limit, self.config.watchdog.lost):
                silent, limit, on = (
                    stream.age(),
                    self.config.watchdog.lost,
                    "s wall, /clock stopped",
                )
        if silent <= limit:
            return None
        return f"no message on {stream.name} for {silent:.3f} {on} (watchdog {limit:g} s)"

    # -- clock ----------------------------------------------------------------------------
    def time(self) -> float:
        """Wall time since connect() [s]."""
        return self.clock.now()

    def advance(self, duration: float) -> None:
        """Wait until the next control deadline, re-sending the gripper command at its rate."""
        self.clock.advance(duration, self._while_waiting)

    def _while_waiting(self, now: float) -> None:
        if now - self._gripper_sent >= 1.0 / self.config.gripper.rate:
            self._send_gripper()
        for stream in self.inputs.values():
            stream.poll()

    # -- arm ------------------------------------------------------------------------------
    def command_joint_positions(self, q: np.ndarray) -> None:
        """Arm set-point [rad] (n,), checked against the joint limits and the step limit."""
        q = command_limits.arm_set_point(q, self.limits)  # a rounding past a limit is sent on it
        self.arm.send(q, self.clock.now(), self.joint_state().position)

    def joint_state(self) -> JointState:
        """The latest arm joint state, stamped when it arrived [s, backend clock]."""
        stream = self.inputs[self.config.arm.joint_states]
        message = stream.poll()
        return conv.arm_state(message, self.joint_names, stream.name, self._stamp(message))

    def _stamp(self, message) -> float:
        """A message's header stamp on the backend clock [s]."""
        return self.clock.since_start(conv.seconds(message.header.stamp))

    # -- gripper --------------------------------------------------------------------------
    def command_grasp_force(self, f_n: float) -> None:
        """Grasp force set-point [N] as a GripperCommand (position 0, max_effort f_n)."""
        f_n = command_limits.grasp_force(f_n, self.cell.gripper.max_force)
        self._gripper_command = msg.GripperCommand(0.0, f_n)
        self._send_gripper()

    def command_gripper_velocity(self, velocity: float) -> None:
        """Finger opening rate [m/s] (> 0 opens) on the velocity interface; cancels a force."""
        self._gripper_command = msg.Float64(command_limits.finger_speed(velocity))
        self._send_gripper()

    def _send_gripper(self) -> None:
        kind = "command" if isinstance(self._gripper_command, msg.GripperCommand) else "velocity"
        self._gripper_writers[kind].write(self._gripper_command)
        self._gripper_sent = self.clock.now()
        if self.bag is not None:
            g = self.config.gripper
            self.bag.record(g.command if kind == "command" else g.velocity, self._gripper_command)

    def gripper_state(self) -> GripperState:
        """Opening [m] and grasp force [N] from the finger joint states."""
        stream = self.inputs[self.config.gripper.joint_states]
        message = stream.poll()
        return conv.gripper_state(message, self._stamp(message))

    # -- fingers --------------------------------------------------------------------------
    def finger_wrench(self, finger: str) -> FingerWrench:
        """The latest 500 Hz sample of one tactile finger (its sensor frame)."""
        stream = self.inputs[conv.finger_topic(self.config.tactile, finger)]
        message = stream.poll()
        return conv.finger_wrench(message, self._stamp(message))

    def T_grasp_finger(self, finger: str) -> np.ndarray:
        """Sensor frame `tactile_<finger>` in the grasp frame at the measured opening. (4, 4)."""
        conv.finger_topic(self.config.tactile, finger)
        return T_grasp_tactile(finger, self.gripper_state().width)

    # -- camera, events -------------------------------------------------------------------
    def rgbd(self) -> RGBDImage:
        """The first RGB-D frame stamped after this call, waited for up to `camera.timeout` [s]
        (StaleFrameError): a frame from before a motion ended must not be judged after it."""
        rgb, depth, info = self.camera.wait(self.clock.source(), self._while_waiting)
        return RGBDImage(
            conv.image_array(rgb),
            conv.image_array(depth),
            conv.intrinsics(info),
            rgb.header.frame_id,
            self._stamp(rgb),
        )

    def events(self) -> list[BackendEvent]:
        """Events a simulated cell reports (std_msgs/String JSON); a real cell reports none."""
        before = self._event_stream.count
        self._event_stream.poll()
        if self._event_stream.count != before:  # keep_last 100: the latest batch holds them all
            self._events = [BackendEvent(**e) for e in json.loads(self._event_stream.latest.data)]
        return list(self._events)

    def link_report(self) -> dict[str, object]:
        """For report.json: the loop's late ticks, message counts, stale streams, the bag."""
        stats = self.clock.stats()
        return {
            "control_rate": self.config.control_rate,
            "clock": "wall" if self.clock.source is time.time else "sim (/clock)",
            "ticks": stats.ticks,
            "late_ticks": stats.late,
            "worst_lateness": stats.worst_lateness,
            "received": {n: s.count for n, s in {**self.inputs, **self.camera.streams}.items()},
            "fault": None if self._fault is None else self._fault.kind,
            "bag": None if self.bag is None else self.bag.path.name,
        }
