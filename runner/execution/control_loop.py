"""The real-time-ish loop: advance the backend one tactile sample, stream the set-point, run the grasp controller.

Every sample the commanded joint state goes to the backend, time advances by the tactile
period, both fingers are read and the grasp controller (when one is installed) turns them
into a grasp-force set-point. The backend's fault state and its new events are checked on every
sample (a fault ends the job, as does a drop while holding), the commanded configuration is checked against the planner's
collision world every few samples.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from runner.api.backend import Backend
from runner.api.observations import BackendEvent
from runner.execution.exceptions import BackendFaultFailure, CollisionFailure, ObjectDroppedFailure
from runner.execution.execution_trace import ExecutionTrace
from runner.execution.grasp_controller import GraspController
from runner.execution.joint_reference import CommandState, Reference
from runner.robot import Robot
from runner.world import World

COLLISION_PERIOD = 0.02  # the command is checked against the collision world this often [s]
WATCH_PERIOD = 0.04  # the watcher is called this often [s]
# Without a grasp controller nothing needs the tactile rate: set-points then go out at 250 Hz, the
# rate the simulated arm servo updates at, which halves the cost of free motions. At 100 Hz the
# 10 ms staircase drove the servo (a PD saturated at the acceleration limits) into a limit cycle
# of 0.05 rad on joint 5 that never settled [s].
FREE_PERIOD = 0.004


class ControlLoop:
    """Owns the commanded state, the controller slot and the trace of one job."""

    def __init__(
        self, backend: Backend, robot: Robot, period: float, trace: ExecutionTrace
    ) -> None:
        self.backend, self.robot, self.tactile_period, self.trace = backend, robot, period, trace
        self.command = CommandState.at_rest(backend.joint_state().position)
        self.controller: GraspController | None = None
        self.holding = False  # a drop ends the job only while this is set
        self.world: World | None = None  # collision world the command is checked against
        self.opening = 0.04  # finger opening [m] used for collision checks
        self.pivot = 0.0  # virtual joint angle [rad] of the held object for collision checks
        self.modality: int | None = None
        self.watch: Callable[[float], None] | None = (
            None  # called every WATCH_EVERY samples with the time
        )
        self._events_seen = len(backend.events())
        self._next_check = self._next_watch = backend.time()
        self._passed: tuple | None = None  # the last configuration the periodic check passed
        self._free_period = max(FREE_PERIOD, period)  # the step without a grasp controller [s]

    @property
    def period(self) -> float:
        """Time one step advances [s]: the tactile period while a grasp controller runs, else FREE_PERIOD."""
        return self.tactile_period if self.controller is not None else self._free_period

    # -- one sample -------------------------------------------------------------------------
    def step(self, reference: Reference | CommandState, period: float | None = None) -> None:
        """Stream one set-point, advance one period [s] (default: self.period), run the controller, check."""
        # Every sample of every motion: the reference is unpacked once, a bare state is not
        # wrapped in a Reference first, and the backend and the period are read once.
        if isinstance(reference, CommandState):
            state, modality, pivot, maneuver = reference, None, None, ""
        else:
            state, modality, pivot, maneuver = reference
        self.command = state
        if pivot is not None:
            self.pivot = pivot
        if modality is not None and modality != self.modality:
            self._switch(modality, maneuver)
        backend, controller = self.backend, self.controller
        own = self.tactile_period if controller is not None else self._free_period
        backend.command_joint_positions(state.q)
        backend.advance(own if period is None else period)
        self._check_fault()
        now = backend.time()
        self.trace.add(now, state.q, backend.joint_state().position, self.pivot)
        if controller is not None:
            self._control(now, own)
        self._check_events()
        if self.world is not None and now >= self._next_check - 1e-9:
            self._next_check = now + COLLISION_PERIOD
            self._periodic_check()
        if self.watch is not None and now >= self._next_watch - 1e-9:
            self._next_watch = now + WATCH_PERIOD
            self.watch(now)

    def _switch(self, modality: int, maneuver: str) -> None:
        self.modality = modality
        if self.controller is not None:
            self.controller.set_modality(modality, maneuver)

    def _control(self, now: float, period: float) -> None:
        """One grasp-controller step on both fingers' samples; its signals and pads to the trace."""
        b, controller = self.backend, self.controller
        left, right = b.finger_wrench("left"), b.finger_wrench("right")
        f_n = controller.step(period, left, right)
        b.command_grasp_force(f_n)
        trace = self.trace
        trace.add_grasp(now, controller.state)
        T_left, T_right = b.T_grasp_finger("left"), b.T_grasp_finger("right")
        trace.add_pads(now, ((left, T_left), (right, T_right)), b.gripper_state().width)

    def _check_fault(self) -> None:
        fault = self.backend.fault()
        if fault is not None:
            raise BackendFaultFailure(
                f"{fault.kind}: {fault.message}", fault.time, fault=fault.kind
            )

    def _check_events(self) -> None:
        events = self.backend.events()
        new, self._events_seen = events[self._events_seen :], len(events)
        drop = next((e for e in new if e.kind == "drop"), None)
        if drop is not None and self.holding:
            raise dropped(drop, self.backend.time())

    def _periodic_check(self) -> None:
        """check_collision, unless the command, pivot, opening and world are the ones it passed
        last (held still, a fifth of the checks): the check is a function of them alone."""
        checked = (self.world, self.command.q.tolist(), self.pivot, self.opening)
        if checked == self._passed:
            return
        self.check_collision()
        self._passed = checked

    def check_collision(self) -> None:
        """CollisionFailure when the commanded configuration hits the collision world."""
        q = self.robot.full_q(self.command.q, self.pivot, self.opening)
        if self.world.in_collision(q):
            pairs = self.world.colliding_pairs(q)
            words = "; ".join(self.world.collisions(q))
            raise CollisionFailure(
                f"commanded configuration collides: {words}",
                self.backend.time(),
                pairs=[list(p) for p in pairs],
                q=self.command.q.tolist(),
            )

    # -- motions ----------------------------------------------------------------------------
    def follow(
        self, reference: Callable[[float], Reference | CommandState], duration: float
    ) -> None:
        """Stream reference(τ) for τ from one period to `duration` [s] (the end included).

        The set-point for τ is sent at the start of the period ending at τ: a position interface
        gets its next target ahead, as a streamed trajectory does.
        """
        tau = 0.0
        while True:
            dt = min(self.period, max(duration - tau, 0.0))
            if dt <= 1e-9:
                break
            tau += dt
            self.step(reference(tau), self._whole(dt))
        if duration <= 1e-9:
            self.step(reference(duration))

    def taus(self, duration: float) -> list[float]:
        """The times τ [s] follow(reference, duration) asks reference for, at the period of now."""
        taus, tau, period = [], 0.0, self.period
        while True:
            dt = min(period, max(duration - tau, 0.0))
            if dt <= 1e-9:
                return taus if duration > 1e-9 else [duration]
            tau += dt
            taus.append(tau)

    def _whole(self, dt: float) -> float:
        """dt rounded up to whole tactile periods (the backend's clock steps) [s]."""
        # math.ceil: np.ceil's integer for a float, without a numpy scalar per sample
        return self.tactile_period * max(1, math.ceil(dt / self.tactile_period - 1e-9))

    def hold(self, duration: float) -> None:
        """Keep the current commanded position for `duration` [s] (at rest)."""
        still = CommandState.at_rest(self.command.q)
        self.follow(lambda _: still, duration)

    def until(self, done: Callable[[], bool], timeout: float) -> bool:
        """Hold position until done() or `timeout` [s]; returns done()."""
        still = CommandState.at_rest(self.command.q)
        end = self.backend.time() + timeout
        while not done():
            if self.backend.time() >= end - 1e-9:
                return False
            self.step(still)
        return True

    def resync(self) -> None:
        """Take the measured joint state as the command (after a stage streamed on its own)."""
        js = self.backend.joint_state()
        self.command = CommandState(
            js.position.copy(), js.velocity.copy(), np.zeros_like(js.position)
        )


def dropped(event: BackendEvent, seen: float) -> ObjectDroppedFailure:
    """The named failure of a drop event stamped by the backend, seen by the loop at `seen` [s] (backend clock)."""
    return ObjectDroppedFailure(
        f"object dropped ({event.cause})",
        event.time,
        cause=event.cause,
        seen_time=seen,
        **event.data,
    )
