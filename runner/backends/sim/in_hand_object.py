"""The held object: a rigid body with three in-plane DOF between two soft pads.

Coordinates live in the pad plane of the grasp frame G (x approach, y, z the grasp axis):
the object's centre of mass c = (c_x, c_y) [m] relative to the pad centre and its rotation
theta [rad] about the grasp axis, relative to the fingers. The loads are gravity and the
grasp frame's own motion (translation acceleration, Euler, centrifugal and Coriolis terms),
so the tilt and the accelerations of the arm change what the pads must hold. Friction is
whatever `BristleField` sums over the two discretised patches. A drop (the pad centre
leaves the gripped face, or contact is lost) is recorded with its time and cause.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import NamedTuple

import numpy as np

from runner.backends.sim.bristle_field import BristleField
from runner.backends.sim.contact_patch import PadParams
from runner.backends.sim.exceptions import SimParameterError
from runner.backends.sim.object_truth import ObjectTruth

GRAVITY_WORLD = (0.0, 0.0, -9.81)  # [m/s^2]

LEFT_PADS = "left_pads"  # the pad centre slid off the gripped face
FORCE_TOO_LOW = "grasp_force_too_low"  # slid off while 2 mu f_n could not carry the in-plane load
CONTACT_LOST = "contact_lost"  # no normal force on any pad while held
# Below this slip speed at the patch rim the contact at most creeps (partial slip of the
# rim): a double step is then as accurate as two single ones, and simulator.py takes it [m/s].
CREEP_SPEED = 1e-3


class FrameMotion(NamedTuple):
    """Motion of the grasp frame: R_world_grasp (3,3), origin acceleration [m/s^2] in world (3,),
    angular velocity [rad/s] and acceleration [rad/s^2] in the grasp frame (3,)."""

    R_world_grasp: np.ndarray
    a_world: np.ndarray
    omega: np.ndarray
    alpha: np.ndarray


def static_frame(R_world_grasp: np.ndarray) -> FrameMotion:
    """A grasp frame held still with orientation R_world_grasp."""
    return FrameMotion(
        np.asarray(R_world_grasp, dtype=float), np.zeros(3), np.zeros(3), np.zeros(3)
    )


class InHandPose(NamedTuple):
    """Object pose relative to the fingers: grasp point (x, y) [m] in the pad plane, theta [rad]."""

    x: float
    y: float
    theta: float


class InHandTwist(NamedTuple):
    """Object slip relative to the fingers: material velocity at the pad centre [m/s], omega [rad/s]."""

    v_x: float
    v_y: float
    omega: float


class DropEvent(NamedTuple):
    """The object left the fingers at `time` [s] because of `cause`; f_n [N], in-plane load [N]."""

    time: float
    cause: str
    f_n: float
    load: float


def _no_wrenches() -> np.ndarray:
    return np.zeros((2, 3))


def _halves(friction: tuple[float, float, float]) -> np.ndarray:
    """Equal pads hold equal, identical bristle fields: each carries half of the total. (2, 3)."""
    half = [0.5 * f for f in friction]
    return np.array([half, half])


def _cross(a: tuple, b: tuple) -> tuple[float, float, float]:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


class InHandObject:
    """The object held between the pads; `step(motion)` advances it by `dt` [s]."""

    def __init__(
        self,
        truth: ObjectTruth,
        pad: PadParams,
        dt: float,
        gravity: tuple[float, float, float] = GRAVITY_WORLD,
    ) -> None:
        if not dt > 0:
            raise SimParameterError("in-hand step dt must be > 0", dt)
        self.truth, self.dt, self.gravity = truth, dt, np.asarray(gravity, dtype=float)
        self.field = BristleField(pad, truth.mu, truth.beta_A, dt)
        self.c = [float(truth.com[0]), float(truth.com[1])]  # CoM in the pad plane [m]
        self.theta = 0.0  # [rad]
        self.u = [0.0, 0.0, 0.0]  # CoM velocity [m/s] (2) and omega [rad/s]
        self._v_O = (0.0, 0.0)  # slip velocity at the pad centre at the end of the last step [m/s]
        self._friction = (
            0.0,
            0.0,
            0.0,
        )  # total pad friction on the object at that time [N, N, N m]
        self.time = 0.0
        self.drop: DropEvent | None = None
        self._load = (0.0, 0.0, 0.0)  # last specific load (s_x, s_y in-plane, s_z axial) [m/s^2]
        self._engaged = False
        self.supported = False  # resting on a support too (scene.py): the pads then carry nothing
        self._external = (0.0, 0.0, 0.0)  # other contacts' wrench at the CoM, in G [N, N, N m]
        self._motion: FrameMotion | None = None  # the motion whose float copy is cached below
        self._motion_floats: tuple = ()

    @property
    def held(self) -> bool:
        """True until a drop happened."""
        return self.drop is None

    @property
    def engaged(self) -> bool:
        """True once the pads have pressed the object (before that it rests where it was)."""
        return self._engaged

    def set_normal_forces(self, f_n: tuple[float, float]) -> None:
        """Pad normal forces (left, right) [N]."""
        self.field.set_normal_forces(np.asarray(f_n, dtype=float))
        self._engaged = self._engaged or self.field.touching

    def axial_load(self) -> float:
        """The object's load along +z_grasp [N] at the last step (gravity minus the frame's acceleration)."""
        return self.truth.mass * self._load[2]

    def set_external_wrench(self, wrench: tuple[float, float, float]) -> None:
        """A contact other than the pads (a support, a push): (f_x [N], f_y [N], tau_z [N m]) at the CoM, in G."""
        self._external = tuple(float(w) for w in wrench)

    def specific_load(self, motion: FrameMotion) -> tuple[float, float, float]:
        """Gravity minus the grasp frame's acceleration at the CoM, in G [m/s^2]: (s_x, s_y, s_z)."""
        if motion is not self._motion:
            g_rel = motion.R_world_grasp.T @ (self.gravity - motion.a_world)
            self._motion = motion
            self._motion_floats = (
                tuple(g_rel.tolist()),
                tuple(np.asarray(motion.omega, float).tolist()),
                tuple(np.asarray(motion.alpha, float).tolist()),
            )
        g_rel, w, al = self._motion_floats
        c3 = (self.c[0], self.c[1], 0.0)
        euler = _cross(al, c3)
        centrifugal = _cross(w, _cross(w, c3))
        coriolis = _cross(w, (self.u[0], self.u[1], 0.0))
        return tuple(g_rel[i] - euler[i] - centrifugal[i] - 2.0 * coriolis[i] for i in range(3))

    @property
    def creeping(self) -> bool:
        """Stuck or creeping: slip at the pad centre plus rotation times the patch radius < CREEP_SPEED."""
        v_x, v_y = self._v_O
        rim = abs(self.u[2]) * self.field.rho_max
        return self._engaged and math.hypot(v_x, v_y) + rim < CREEP_SPEED

    def step(self, motion: FrameMotion, h: int = 1) -> None:
        """Advance by h dt: linearly-implicit Euler on (c, theta), exact bristle relaxation."""
        self.time += h * self.dt
        if not (self.held and self._engaged) or self.supported:
            return
        if not self.field.touching:
            self._record_drop(CONTACT_LOST)
            return
        self._load = s = self.specific_load(motion)
        self._integrate(s, self._motion_floats[2][2], h)
        self._check_face()

    def _integrate(self, s: tuple, alpha_z: float, h: int) -> None:
        m, inertia, dt = self.truth.mass, self.truth.inertia, h * self.dt
        (vx, vy, w), (cx, cy) = self.u, self.c
        # The slip at the pad centre that ended the last step (c has moved by dt v since: 2nd order).
        f0x, f0y, t0, s0, sx, sy, s2 = self.field.linearise(self._v_O, w, h)
        # Move the friction sums from the pad centre to the CoM, where the mass matrix is diagonal.
        t0c = t0 - (cx * f0y - cy * f0x)
        a, b = dt * (sx - cx * s0), dt * (sy - cy * s0)
        big_a = m + dt * s0
        big_c = inertia + dt * (s2 - 2.0 * (cx * sx + cy * sy) + (cx * cx + cy * cy) * s0)
        ex, ey, et = self._external
        r1 = m * vx + dt * (f0x + m * s[0] + ex)
        r2 = m * vy + dt * (f0y + m * s[1] + ey)
        r3 = inertia * w + dt * (t0c - inertia * alpha_z + et)
        w_new = (r3 + (b * r1 - a * r2) / big_a) / (big_c - (a * a + b * b) / big_a)
        vx_new, vy_new = (r1 + b * w_new) / big_a, (r2 - a * w_new) / big_a
        self._v_O = (vox, voy) = (vx_new + w_new * cy, vy_new - w_new * cx)
        self.field.commit(self._v_O, w_new)
        # The pads' total friction at the step's end, f_j' = f0_j - D_j v_j' summed (about the pad
        # centre): the sums are at hand, so the sensors need no pass over the elements.
        self._friction = (
            f0x - s0 * vox + w_new * sy,
            f0y - s0 * voy - w_new * sx,
            t0 + vox * sy - voy * sx - w_new * s2,
        )
        self.u = [vx_new, vy_new, w_new]
        self.c = [cx + dt * vx_new, cy + dt * vy_new]
        self.theta += dt * w_new

    def pose(self) -> InHandPose:
        """Grasp point and rotation relative to the fingers."""
        ct, st = math.cos(self.theta), math.sin(self.theta)
        rx, ry = self.truth.com
        return InHandPose(
            self.c[0] - (ct * rx - st * ry), self.c[1] - (st * rx + ct * ry), self.theta
        )

    def twist(self) -> InHandTwist:
        """Slip velocity of the object at the pad centre and its rotation rate."""
        (vx, vy, w), (cx, cy) = self.u, self.c
        return InHandTwist(vx + w * cy, vy - w * cx, w)

    def pad_wrenches(self) -> np.ndarray:
        """Friction (f_x, f_y, tau_z) each pad applies to the object about its centre, in G. Shape (2, 3)."""
        return self.pad_wrenches_later()()

    def pad_wrenches_later(self) -> Callable[[], np.ndarray]:
        """`pad_wrenches` of now, computed when called (a tactile sample is rarely read)."""
        if not self.held:
            return _no_wrenches
        f_n = self.field.f_n
        if f_n[0] != f_n[1] or self.supported:
            return self.field.pad_wrenches_later()
        friction = self._friction  # a tuple: the next step replaces it
        return lambda: _halves(friction)

    def _pad_centre_on_face(self) -> tuple[float, float]:
        """The pad centre in the object's in-plane frame (origin at the grasp point at grasp time)."""
        x, y, th = self.pose()
        ct, st = math.cos(th), math.sin(th)
        return -(ct * x + st * y), -(-st * x + ct * y)

    def _check_face(self) -> None:
        q = self._pad_centre_on_face()
        lo, hi = self.truth.face_min, self.truth.face_max
        if not (lo[0] <= q[0] <= hi[0] and lo[1] <= q[1] <= hi[1]):
            capacity = self.truth.mu * float(self.field.f_n.sum())
            load = self.truth.mass * math.hypot(self._load[0], self._load[1])
            self._record_drop(FORCE_TOO_LOW if capacity < load else LEFT_PADS)

    def _record_drop(self, cause: str) -> None:
        load = self.truth.mass * math.hypot(self._load[0], self._load[1])
        self.drop = DropEvent(self.time, cause, float(self.field.f_n.sum()), load)
        self.field.release()
