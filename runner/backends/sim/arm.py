"""The arm: the cell's URDF through Pinocchio, joint set-point tracking within limits.

The joint servo is a critically damped second-order tracker (the iiwa's position mode
seen from outside) saturated by the URDF's position and velocity limits and by
acceleration limits. The grasp frame's orientation, linear acceleration, angular velocity
and angular acceleration come from Pinocchio's forward kinematics; they load the object.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pinocchio as pin

from runner.api.exceptions import CommandError, UnknownFrameError
from runner.backends.sim.in_hand_object import FrameMotion

ARM_JOINTS = tuple(f"iiwa_joint_{i}" for i in range(1, 8))
FINGER_JOINTS = ("wsg_finger_left_joint", "wsg_finger_right_joint")
# KUKA publishes no acceleration limits; these are the values the servo saturates at [rad/s^2].
ACCELERATION_LIMITS = (3.0, 3.0, 3.5, 3.5, 4.0, 5.0, 5.0)


@dataclass(frozen=True)
class ArmParams:
    """urdf path; T_world_base (4,4); grasp/camera frame names; servo bandwidth [rad/s]."""

    urdf: Path
    T_world_base: np.ndarray
    grasp_frame: str = "grasp_frame"
    camera_frame: str = "camera_optical_frame"
    bandwidth: float = 40.0

    @staticmethod
    def from_config(robot) -> "ArmParams":
        """From a cell's `robot:` block (runner.config.cell.RobotConfig)."""
        return ArmParams(Path(robot.urdf), robot.base.matrix(), robot.grasp_frame, robot.camera_frame)


def _frame_id(model: pin.Model, name: str) -> int:
    if not model.existFrame(name):
        raise UnknownFrameError(name, [f.name for f in model.frames])
    return model.getFrameId(name)


class Arm:
    """Seven joints tracking streamed set-points; `step(dt)` advances the servo."""

    def __init__(self, params: ArmParams, q0: np.ndarray) -> None:
        self.params = params
        self.model = pin.buildModelFromUrdf(str(params.urdf))
        self.data = self.model.createData()
        idx = lambda n: self.model.joints[self.model.getJointId(n)].idx_q  # noqa: E731
        self._arm = np.array([idx(n) for n in ARM_JOINTS])
        self._fingers = np.array([idx(n) for n in FINGER_JOINTS])
        self.lower = self.model.lowerPositionLimit[self._arm].copy()
        self.upper = self.model.upperPositionLimit[self._arm].copy()
        self.v_max = self.model.velocityLimit[self._arm].copy()
        self.a_max = np.array(ACCELERATION_LIMITS)
        self.q = self._checked(q0)
        self.v = np.zeros(7)
        self.a = np.zeros(7)
        self.q_set = self.q.copy()
        self.width = 0.0
        self.grasp_id = _frame_id(self.model, params.grasp_frame)
        self.camera_id = _frame_id(self.model, params.camera_frame)
        self._R_world_base = np.asarray(params.T_world_base)[:3, :3]

    def _checked(self, q: np.ndarray) -> np.ndarray:
        q = np.asarray(q, dtype=float)
        if q.shape != (7,) or not np.isfinite(q).all():
            raise CommandError("arm set-point must be 7 finite joint angles [rad]", q)
        return np.maximum(np.minimum(q, self.upper), self.lower)  # np.clip's dispatch costs more, every sample

    def command(self, q_set: np.ndarray) -> None:
        """New joint position set-point [rad], clipped into the joint limits."""
        self.q_set = self._checked(q_set)

    def step(self, dt: float) -> None:
        """Advance the servo by dt [s] (semi-implicit Euler, saturated)."""
        wn = self.params.bandwidth
        # np.minimum/maximum rather than np.clip: the same saturation without clip's overhead.
        a = np.maximum(np.minimum(wn * wn * (self.q_set - self.q) - 2.0 * wn * self.v, self.a_max), -self.a_max)
        v = np.maximum(np.minimum(self.v + a * dt, self.v_max), -self.v_max)
        q = np.maximum(np.minimum(self.q + v * dt, self.upper), self.lower)
        v[(q == self.lower) | (q == self.upper)] = 0.0  # stopped at a joint limit
        self.a = (v - self.v) / dt
        self.q, self.v = q, v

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
        pin.forwardKinematics(self.model, self.data, self._full(self.q, self.width / 2.0),
                              self._full(self.v, 0.0), self._full(self.a, 0.0))
        placement = pin.updateFramePlacement(self.model, self.data, self.grasp_id)
        lwa = pin.getFrameClassicalAcceleration(self.model, self.data, self.grasp_id, pin.LOCAL_WORLD_ALIGNED)
        vel = pin.getFrameVelocity(self.model, self.data, self.grasp_id, pin.LOCAL)
        acc = pin.getFrameAcceleration(self.model, self.data, self.grasp_id, pin.LOCAL)
        R = self._R_world_base @ placement.rotation
        return FrameMotion(R, self._R_world_base @ lwa.linear, vel.angular.copy(), acc.angular.copy())

    def T_world_frame(self, name: str) -> np.ndarray:
        """Pose of a URDF frame in the world at the current joint state. Shape (4, 4)."""
        fid = _frame_id(self.model, name)
        pin.framesForwardKinematics(self.model, self.data, self._full(self.q, self.width / 2.0))
        return np.asarray(self.params.T_world_base) @ self.data.oMf[fid].homogeneous
