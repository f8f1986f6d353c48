"""`SimDriver`: the embedded simulator served as a ROS 2 cell, on the topics of the cell's `ros2:`.

The simulator (runner.backends.sim) is stepped at the tactile rate, paced to be no faster than
real time; its time goes out on /clock and stamps every message (as Gazebo does for nodes with
use_sim_time), so a client following /clock sees consistent physics even when the plant runs
slower than real time (`sim_clock=False`: wall-clock stamps, no /clock). Each tick takes the
latest commands (arm on its interface, the WSG-50 velocity, a GripperCommand force), advances
the plant one tactile period, and publishes the arm and finger joint states and both wrenches; RGB-D frames + CameraInfo go out at `camera_rate`
[Hz] (rendering is the costly part), the scene's events as JSON on `ros2.events`. Commands are
held between messages, as a ros2_control hardware interface holds them. It knows nothing of
the client: what it serves is what a real cell's drivers would.

With a `tray` queue, the task's products are put into the scene one after the other
(runner.backends.ros2.tray_queue). `mute` silences streams (topic -> seconds after the first
pick) to test the client's watchdog.
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable

import numpy as np

from runner.api.exceptions import CommandError
from runner.backends.ros2 import conversions as conv
from runner.backends.ros2 import messages as msg
from runner.backends.ros2.participant import Participant, qos, take
from runner.backends.ros2.tray_queue import TrayQueue
from runner.backends.sim.sim_backend import SimBackend

CATCH_UP = 0.02  # [s] behind real time that serve() makes up for; more is let go
GRIPPER_EVERY = 5  # ticks between finger joint states (100 Hz at 500 Hz)


def _plain(value):
    """JSON-ready copy of an event's data (arrays become lists)."""
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    return value.tolist() if isinstance(value, np.ndarray | np.generic) else value


class SimDriver:
    """Serves `sim` (a SimBackend with its scene) over DDS as the cell `cell` (its `ros2:`)."""

    def __init__(
        self,
        sim: SimBackend,
        cell,
        camera_rate: float = 15.0,
        mute: dict[str, float] | None = None,
        sim_clock: bool = True,
        tray: TrayQueue | None = None,
    ) -> None:
        self.sim, self.cell, self.config = sim, cell, cell.ros2
        self.sim_clock = sim_clock  # stamp with simulated time and publish it on /clock
        self.tray = tray or TrayQueue([])
        self.tray.update(sim)
        self.dt = 1.0 / cell.tactile.rate
        self.camera_every = max(1, round(cell.tactile.rate / camera_rate))
        self.mute = dict(mute or {})
        self.link = Participant.of(self.config)
        self._open_streams()
        self.ticks = 0
        self._events_sent = 0
        self._picked_at: float | None = None
        self._q_ref = sim.joint_state().position.copy()

    def _open_streams(self) -> None:
        c, link = self.config, self.link
        sensor, command = (qos(q.reliability, q.depth) for q in (c.sensor_qos, c.command_qos))
        arm_type = (
            msg.JointTrajectory if c.arm.interface == "joint_trajectory" else msg.Float64MultiArray
        )
        self.arm_in = link.reader(getattr(c.arm, c.arm.interface), arm_type, command)
        self.velocity_in = link.reader(c.gripper.velocity, msg.Float64, command)
        self.force_in = link.reader(c.gripper.command, msg.GripperCommand, command)
        topics = (c.arm.joint_states, c.gripper.joint_states, c.tactile.left, c.tactile.right)
        kinds = (msg.JointState, msg.JointState, msg.WrenchStamped, msg.WrenchStamped)
        topics += (c.camera.rgb, c.camera.depth, c.camera.info)
        kinds += (msg.Image, msg.Image, msg.CameraInfo)
        self.out = {t: link.writer(t, k, sensor) for t, k in zip(topics, kinds)}
        self.events_out = link.writer(c.events, msg.String, qos("reliable", 100))
        self.clock_out = link.writer(c.clock_topic, msg.Clock, sensor)

    # -- one tick -------------------------------------------------------------------------
    def tick(self) -> None:
        """Take the commands, advance one tactile period, publish what is due."""
        self._take_commands()
        self.sim.advance(self.dt)
        self.ticks += 1
        now = self.sim.time() if self.sim_clock else time.time()
        if self.sim_clock:
            self.clock_out.write(msg.Clock(conv.stamp(now)))
        self._publish_state(now)
        if self.ticks % self.camera_every == 0:
            self._publish_frame(now)
        self._publish_events()

    def _take_commands(self) -> None:
        for message in take(self.arm_in):
            self._arm_command(message)
        if self.config.arm.interface == "forward_velocity" and self._v is not None:
            self._q_ref = self._q_ref + self._v * self.dt
            self._command_arm(self._q_ref)
        for message in take(self.velocity_in):
            self.sim.command_gripper_velocity(message.data)
        for message in take(self.force_in):
            self.sim.command_grasp_force(message.max_effort)

    _v: np.ndarray | None = None

    def _arm_command(self, message) -> None:
        interface = self.config.arm.interface
        if interface == "forward_velocity":
            self._v = np.asarray(message.data, dtype=float)
        elif interface == "joint_trajectory" and message.points:
            self._command_arm(np.asarray(message.points[-1].positions, dtype=float))
        elif interface == "forward_position":
            self._command_arm(np.asarray(message.data, dtype=float))

    def _command_arm(self, q: np.ndarray) -> None:
        try:
            self.sim.command_joint_positions(q)
        except CommandError as error:  # a real controller refuses it and holds: so does this one
            print(f"sim-driver: refused arm command: {error}", flush=True)

    def _live(self, topic: str) -> bool:
        """The stream is not muted yet (mute: seconds after the first pick)."""
        after = self.mute.get(topic)
        return after is None or self._picked_at is None or self.sim.time() < self._picked_at + after

    def _write(self, topic: str, message) -> None:
        if self._live(topic):
            self.out[topic].write(message)

    def _publish_state(self, now: float) -> None:
        c, sim = self.config, self.sim
        js = sim.joint_state()
        self._write(c.arm.joint_states, conv.joint_state(now, js.names, js.position, js.velocity))
        self._write(c.tactile.left, conv.wrench(now, sim.finger_wrench("left")))
        self._write(c.tactile.right, conv.wrench(now, sim.finger_wrench("right")))
        if self.ticks % GRIPPER_EVERY == 0:
            fingers = tuple(self.cell.robot.finger_joints)
            state = conv.gripper_joint_state(now, fingers, sim.gripper_state())
            self._write(c.gripper.joint_states, state)

    def _publish_frame(self, now: float) -> None:
        c, frame = self.config.camera, self.sim.rgbd()
        self._write(c.rgb, conv.rgb_image(now, frame.rgb, frame.frame))
        self._write(c.depth, conv.depth_image(now, frame.depth, frame.frame))
        self._write(c.info, conv.camera_info(now, frame.intrinsics, frame.frame))

    def _publish_events(self) -> None:
        events = self.sim.events()
        if len(events) == self._events_sent:
            return
        self.tray.update(self.sim)
        if self._picked_at is None and any(e.kind == "pick" for e in events):
            self._picked_at = next(e.time for e in events if e.kind == "pick")
        payload = [_plain(vars(e)) for e in events]
        self.events_out.write(msg.String(json.dumps(payload)))
        self._events_sent = len(events)

    # -- the loop -------------------------------------------------------------------------
    def serve(self, done: Callable[[], bool] = lambda: False) -> None:
        """Tick in real time until `done()` (or a KeyboardInterrupt: SIGINT, SIGTERM)."""
        started = start = time.monotonic()
        first = self.ticks
        while not done():
            self.tick()
            ahead = start + (self.ticks - first) * self.dt - time.monotonic()
            if ahead > 0:
                time.sleep(ahead)
            elif ahead < -CATCH_UP:  # behind: carry on from here, no burst faster than real time
                start, first = start - ahead, self.ticks
            self.wall = time.monotonic() - started

    wall = 0.0  # [s] serve() has run

    def held(self) -> str | None:
        """The product in the fingers (picked, not placed since), None when the hand is empty."""
        held = None
        for e in self.sim.events():
            if e.kind == "pick":
                held = e.data.get("product")
            elif e.kind == "place" and e.data.get("product") == held:
                held = None
        return held

    def status(self) -> str:
        """One line for a person: time served, real-time factor, what the fingers hold."""
        g, held = self.sim.gripper_state(), self.held()
        hand = f"holding {held} with {g.force:.2f} N" if held else "hand empty"
        return (
            f"{self.sim.time():.1f} s simulated in {self.wall:.1f} s wall "
            f"({self.real_time_factor():.2f}x real time); {hand}, opening {g.width * 1000:.1f} mm"
        )

    def real_time_factor(self) -> float:
        """Simulated seconds per wall second served [-] (<= 1: paced to real time)."""
        return self.sim.time() / self.wall if self.wall > 0 else float("nan")
