"""The arm: the cell's URDF through Pinocchio, joint set-point tracking within limits.

The joint servo is a critically damped second-order tracker (an industrial arm's position
mode seen from outside) saturated by the URDF's position and velocity limits and by the
cell's acceleration limits. Which joints are the arm and the fingers the cell says
(runner.api.RobotSpec). The grasp frame's orientation, linear acceleration, angular velocity
and angular acceleration come from Pinocchio's forward kinematics; they load the object.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from runner.api.exceptions import CommandError, UnknownFrameError
from runner.api.robot_spec import RobotSpec, joint_positions
from runner.backends.sim.in_hand_object import FrameMotion


@dataclass(frozen=True)
class ArmParams:
    """The cell's robot spec; T_world_base (4,4); servo bandwidth [rad/s]."""

    spec: RobotSpec
    T_world_base: np.ndarray
    bandwidth: float = 40.0

    @staticmethod
    def from_cell(cell) -> ArmParams:
        """From a cell (runner.config.cell.CellConfig): its robot spec and base."""
        return ArmParams(RobotSpec.from_cell(cell), cell.robot.base.matrix())


def _frame_id(model: pin.Model, name: str) -> int:
    if not model.existFrame(name):
        raise UnknownFrameError(name, [f.name for f in model.frames])
    return model.getFrameId(name)


class Arm:
    """The n arm joints tracking streamed set-points; `step(dt)` advances the servo."""

    def __init__(self, params: ArmParams, q0: np.ndarray) -> None:
        self.params = params
        self.model = pin.buildModelFromUrdf(str(params.spec.urdf))
        self.data = self.model.createData()
        self._arm = joint_positions(self.model, params.spec.arm_joints)
        self._fingers = joint_positions(self.model, params.spec.finger_joints)
        self.lower = self.model.lowerPositionLimit[self._arm].copy()
        self.upper = self.model.upperPositionLimit[self._arm].copy()
        self.v_max = self.model.velocityLimit[self._arm].copy()
        self.a_max = np.array(params.spec.acceleration_limits, float)
        # Fixed once built: per joint (a_max, v_max, lower, upper) as floats for step's loop.
        self._joint_limits = tuple(
            zip(self.a_max.tolist(), self.v_max.tolist(), self.lower.tolist(), self.upper.tolist())
        )
        q = self._checked_floats(q0)
        self.q_set = np.array(q)
        # q_set, q and v as floats: only this class writes them (q, v, a and q_set are read-only
        # outside it) and step reads floats; q, v and a become arrays when read (`_arrays`).
        self._floats = (q, q, [0.0] * len(q))
        self._a_floats = [0.0] * len(q)
        self._arrays: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None
        self.width = 0.0
        self.grasp_id = _frame_id(self.model, params.spec.grasp_frame)
        self.camera_id = _frame_id(self.model, params.spec.camera_frame)
        self._R_world_base = np.asarray(params.T_world_base)[:3, :3]
        self._frame_ids: dict[str, int] = {}

    @property
    def q(self) -> np.ndarray:
        """Joint positions [rad] (n,), read-only."""
        return self._state()[0]

    @property
    def v(self) -> np.ndarray:
        """Joint velocities [rad/s] (n,), read-only."""
        return self._state()[1]

    @property
    def a(self) -> np.ndarray:
        """Joint accelerations of the last servo step [rad/s^2] (n,), read-only."""
        return self._state()[2]

    def _state(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """q, v, a as arrays, made on the first read after a step: many steps are not read."""
        if self._arrays is None:
            _, q, v = self._floats
            self._arrays = (np.array(q), np.array(v), np.array(self._a_floats))
        return self._arrays

    def _checked_floats(self, q: np.ndarray) -> list[float]:
        """q [rad] clipped into the joint limits, as floats (CommandError: not n finite angles).

        On floats, joint by joint: np.asarray, isfinite, minimum and maximum on (n,) cost more
        than the test, every sample; the limits are ordered, so the same numbers.
        """
        q = np.asarray(q, dtype=float)
        n = len(self._arm)
        if q.shape != (n,):
            raise CommandError(f"arm set-point must be {n} finite joint angles [rad]", q)
        clipped = []
        for x, (_, _, lower, upper) in zip(q.tolist(), self._joint_limits):
            if not math.isfinite(x):
                raise CommandError(f"arm set-point must be {n} finite joint angles [rad]", q)
            clipped.append(lower if x < lower else upper if x > upper else x)
        return clipped

    def command(self, q_set: np.ndarray) -> None:
        """New joint position set-point [rad], clipped into the joint limits."""
        floats = self._checked_floats(q_set)
        self.q_set = np.array(floats)
        self._floats = (floats, *self._floats[1:])

    def step(self, dt: float) -> None:
        """Advance the servo by dt [s] (semi-implicit Euler, saturated).

        Joint by joint on floats: the very IEEE operations numpy did on the (n,) arrays, in the same
        order (the limits are nonzero and ordered, so the comparisons pick the numbers min/max
        picked), at a sixth of numpy's cost and about half that of min/max calls.
        """
        wn = self.params.bandwidth
        k, c = wn * wn, 2.0 * wn
        q, v, a = [], [], []
        q_set, q_old, v_old = self._floats
        for qs, q_i, v_i, (a_max, v_max, lower, upper) in zip(
            q_set, q_old, v_old, self._joint_limits
        ):
            a_new = k * (qs - q_i) - c * v_i
            a_new = a_max if a_new > a_max else -a_max if a_new < -a_max else a_new
            v_new = v_i + a_new * dt
            v_new = v_max if v_new > v_max else -v_max if v_new < -v_max else v_new
            q_new = q_i + v_new * dt
            if q_new >= upper or q_new <= lower:  # stopped at a joint limit
                q_new, v_new = (upper if q_new >= upper else lower), 0.0
            q.append(q_new)
            v.append(v_new)
            a.append((v_new - v_i) / dt)
        self._floats, self._a_floats, self._arrays = (q_set, q, v), a, None

    def _full(self, x: np.ndarray, fingers: float) -> np.ndarray:
        full = np.zeros(self.model.nq)
        full[self._arm] = x
        full[self._fingers] = fingers
        return full

    def full_q(self) -> np.ndarray:
        """The URDF's configuration (nq,): arm joints and each finger at half the opening [m]."""
        return self._full(self.q, self.width / 2.0)

    def grasp_motion(self) -> FrameMotion:
        """Grasp frame orientation, acceleration (world) and angular rates (grasp frame)."""
        pin.forwardKinematics(
            self.model,
            self.data,
            self._full(self.q, self.width / 2.0),
            self._full(self.v, 0.0),
            self._full(self.a, 0.0),
        )
        placement = pin.updateFramePlacement(self.model, self.data, self.grasp_id)
        lwa = pin.getFrameClassicalAcceleration(
            self.model, self.data, self.grasp_id, pin.LOCAL_WORLD_ALIGNED
        )
        vel = pin.getFrameVelocity(self.model, self.data, self.grasp_id, pin.LOCAL)
        acc = pin.getFrameAcceleration(self.model, self.data, self.grasp_id, pin.LOCAL)
        R = self._R_world_base @ placement.rotation
        return FrameMotion(
            R, self._R_world_base @ lwa.linear, vel.angular.copy(), acc.angular.copy()
        )

    def T_world_frame(self, name: str) -> np.ndarray:
        """Pose of a URDF frame in the world at the current joint state. Shape (4, 4)."""
        fid = self._frame_ids.get(name)
        if (
            fid is None
        ):  # looked up once: the scene tick asks for the grasp frame 100 times a second
            fid = self._frame_ids[name] = _frame_id(self.model, name)
        pin.framesForwardKinematics(self.model, self.data, self._full(self.q, self.width / 2.0))
        return np.asarray(self.params.T_world_base) @ self.data.oMf[fid].homogeneous
