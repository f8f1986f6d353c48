"""The embedded simulator: arm, gripper, held object and tactile fingers on one fixed-step clock.

Rates (appendix C, B): plant and gripper at 1/dt (1 kHz by default), gripper interface at
50 Hz, tactile sensors at 500 Hz, arm servo and grasp-frame kinematics every
`arm_every` plant steps. Everything random draws from one seeded generator, so a run is
replayed exactly from its seed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from runner.api.exceptions import UnknownFrameError
from runner.api.observations import BackendEvent, FingerWrench, GripperState
from runner.backends.sim.arm import Arm
from runner.backends.sim.contact_patch import PadParams, penetration_from_force
from runner.backends.sim.exceptions import SimParameterError
from runner.backends.sim.gripper import Gripper, GripperForceLoop, GripperParams
from runner.backends.sim.in_hand_object import FrameMotion, InHandObject, static_frame
from runner.backends.sim.object_truth import ObjectTruth
from runner.backends.sim.tactile_sensor import TactileParams, TactileSensors, pad_loads_in_tactile

FORCE_UPDATE_TOLERANCE = 1e-3  # relative pad-force change that re-shapes the contact patches [-]


def _moved(pads: tuple[float, float], old: tuple[float, float]) -> bool:
    """Has a pad force [N] moved by FORCE_UPDATE_TOLERANCE, or a contact appeared or vanished?

    A loop, not any() over a generator: the generator's set-up costs more, every held step.
    """
    for p, q in zip(pads, old):
        if abs(p - q) > FORCE_UPDATE_TOLERANCE * max(p, 1e-3) or (p == 0.0) != (q == 0.0):
            return True
    return False


@dataclass(frozen=True)
class SimParams:
    """dt [s] plant step; arm_every [-] plant steps per arm update; seed of every noise stream;
    adaptive: double steps (even steps only, so the 500 Hz samples keep their times) while the
    object sticks or creeps in the fingers; arm_every and the sensor period must be even."""

    dt: float = 1e-3
    arm_every: int = 4
    seed: int = 0
    adaptive: bool = True

    def __post_init__(self) -> None:
        if not self.dt > 0 or self.arm_every < 1 or (self.adaptive and self.arm_every % 2):
            raise SimParameterError(
                "sim dt must be > 0 and arm_every >= 1 (even when adaptive)", self
            )


class Simulator:
    """Owns every simulated part and the clock; `advance(duration)` runs it."""

    def __init__(
        self,
        pad: PadParams,
        gripper: GripperParams,
        tactile: TactileParams,
        params: SimParams = SimParams(),
        arm: Arm | None = None,
        R_world_grasp: np.ndarray | None = None,
        width: float = 0.1,
    ) -> None:
        self.params, self.pad, self.arm = params, pad, arm
        self.rng = np.random.default_rng(params.seed)
        self.gripper = Gripper(gripper, pad, width)
        self.force_loop = GripperForceLoop(gripper)
        self.sensors = TactileSensors(tactile, self.rng)
        self._sensor_every = max(1, round(1.0 / (tactile.rate * params.dt)))
        if params.adaptive and self._sensor_every % 2:
            raise SimParameterError(
                "adaptive stepping needs an even number of plant steps per tactile sample",
                (params.dt, tactile.rate),
            )
        fixed = np.eye(3) if R_world_grasp is None else R_world_grasp
        self._motion: FrameMotion = arm.grasp_motion() if arm is not None else static_frame(fixed)
        self._motion_due = False  # the arm stepped since _motion was computed
        self.object: InHandObject | None = None
        self.events: list[BackendEvent] = []
        self.steps = 0
        self._force_set: float | None = None
        self._pad_forces = (0.0, 0.0)

    @property
    def motion(self) -> FrameMotion:
        """The grasp frame's motion at the last arm update, by forward kinematics on first use after it
        (the arm has not moved since, so the same numbers as computing it at the update)."""
        if self._motion_due:
            self._motion, self._motion_due = self.arm.grasp_motion(), False
        return self._motion

    @property
    def time(self) -> float:
        """Simulated time [s]."""
        return self.steps * self.params.dt

    # -- commands -----------------------------------------------------------------------
    def attach(self, truth: ObjectTruth, f_n: float | None = None) -> InHandObject:
        """Put an object between the pads (its face at the pad centre), e.g. when a scene picks it.

        With f_n [N] the grasp is already established (closed on the supported object and
        then let go of the support): the fingers stand at the penetration carrying f_n and
        the force loop holds f_n.
        """
        self.object = InHandObject(truth, self.pad, self.params.dt)
        self._pad_forces = (-1.0, -1.0)  # force the patches to be shaped on the next step
        if f_n is not None:
            self.gripper.width = truth.thickness - 2.0 * penetration_from_force(f_n, self.pad)
            self.gripper.f_n = f_n
            self._step_object_forces()
            self._sample_sensors()  # the force loop starts from a reading, not from zero
            self._force_set = None
            self.command_grasp_force(f_n)
            self.force_loop.reset(f_n)
        return self.object

    def detach(self) -> None:
        """Take the object away (placed, or gone)."""
        self.object = None

    def command_grasp_force(self, f_n: float) -> None:
        """Pad force set-point [N] through the 50 Hz force loop."""
        if self._force_set is None:
            self.force_loop.reset(self.measured_force())
        self._force_set = max(0.0, float(f_n))

    def command_gripper_velocity(self, velocity: float) -> None:
        """Raw opening-rate command [m/s]; leaves force mode."""
        self._force_set = None
        self.gripper.command_velocity(float(velocity))

    # -- stepping -----------------------------------------------------------------------
    def advance(self, duration: float) -> None:
        """Run for `duration` [s] (rounded to whole plant steps)."""
        self.run_until(self.steps + max(0, round(duration / self.params.dt)))

    def run_until(self, step: int) -> None:
        """Step until the clock reads `step` plant steps."""
        while self.steps < step:
            self.step(step - self.steps)

    def _step_size(self, remaining: int) -> int:
        """2 plant steps at once on even steps while the object sticks or creeps (or none is held)."""
        if remaining < 2 or self.steps % 2 or not self.params.adaptive:
            return 1
        obj = self.object
        return 2 if obj is None or obj.drop is not None or obj.creeping else 1

    def step(self, remaining: int = 1) -> None:
        """One (or, see _step_size, two) plant steps: arm, gripper interface and fingers, object, sensors."""
        h, p, gripper, obj = self._step_size(remaining), self.params, self.gripper, self.object
        dt = h * p.dt
        if self.arm is not None and self.steps % p.arm_every == 0:
            self.arm.width = gripper.width
            self.arm.step(p.dt * p.arm_every)
            self._motion_due = True  # only a held object reads it: forward kinematics on first use
        if self._force_set is not None and gripper.tick_due(dt):
            gripper.command_velocity(self.force_loop.update(self._force_set, self.measured_force()))
        held = obj is not None and obj.drop is None  # obj.held, without the property's call
        gripper.step(dt, obj.truth.thickness if held else None)
        if held:
            self._step_object(h)
        self.steps += h
        if self.steps % self._sensor_every == 0:
            self._sample_sensors()

    def _step_object_forces(self) -> None:
        """Re-shape the patches when a pad force moved by more than the tolerance.

        The object floats between the pads: a load along the grasp axis moves it onto the pad
        it pushes towards until the pad forces differ by that load. Split to first order (equal
        pad stiffness), f_left - f_right = axial load, the squeeze f_n staying their mean.
        """
        f = self.gripper.f_n
        half = 0.5 * self.object.axial_load() if f > 0.0 else 0.0
        pads = (max(f + half, 0.0), max(f - half, 0.0))  # left pad on +z_grasp
        if _moved(pads, self._pad_forces):
            self._pad_forces = pads
            self.object.set_normal_forces(pads)

    def _step_object(self, h: int) -> None:
        self._step_object_forces()
        self.object.step(self.motion, h)
        if not self.object.held:
            d = self.object.drop  # d.time is the held object's own clock, which starts at the pick
            now = (self.steps + h) * self.params.dt
            self.events.append(BackendEvent(now, "drop", d.cause, {"f_n": d.f_n, "load": d.load}))

    def _sample_sensors(self) -> None:
        if self.object is None or not self.object.held:  # nothing loads the pads: noise and bias
            self.sensors.record(self.steps * self.params.dt, None)  # self.time, without the call
            return
        # Formed only if this sample is read: most are not (the controller reads at its own rate).
        friction, pads = self.object.pad_wrenches_later(), self._pad_forces
        self.sensors.record(self.time, lambda: pad_loads_in_tactile(friction(), pads))

    # -- read-outs ----------------------------------------------------------------------
    def finger_wrench(self, finger: str) -> FingerWrench:
        """Latest tactile sample of `finger`."""
        if finger not in self.sensors.last:
            raise UnknownFrameError(finger, list(self.sensors.last))
        return self.sensors.last[finger]

    def measured_force(self) -> float:
        """Grasp force as the fingers measure it: mean normal load of the two sensors [N]."""
        return 0.5 * sum(w.f_n for w in self.sensors.last.values())

    def gripper_state(self) -> GripperState:
        """Opening [m], measured force [N], opening rate [m/s]."""
        g = self.gripper
        return GripperState(g.width, self.measured_force(), g.velocity, self.time)
