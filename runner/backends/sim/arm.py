"""The arm: the cell's URDF through Pinocchio, joint set-point tracking within limits.

The joint servo is a critically damped second-order tracker (an industrial arm's position
mode seen from outside) saturated by the URDF's position and velocity limits and by the
cell's acceleration limits. Which joints are the arm and the fingers the cell says
(runner.api.RobotSpec). The grasp frame's orientation, linear acceleration, angular velocity
and angular acceleration come from Pinocchio's forward kinematics; they load the object.
"""

from __future__ import annotations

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
        self.q = self._checked(q0)
        self.v = np.zeros(len(self._arm))
        self.a = np.zeros(len(self._arm))
        self.q_set = self.q.copy()
        self.width = 0.0
        self.grasp_id = _frame_id(self.model, params.spec.grasp_frame)
        self.camera_id = _frame_id(self.model, params.spec.camera_frame)
        self._R_world_base = np.asarray(params.T_world_base)[:3, :3]
        self._frame_ids: dict[str, int] = {}

    def _checked(self, q: np.ndarray) -> np.ndarray:
        q = np.asarray(q, dtype=float)
        n = len(self._arm)
        if q.shape != (n,) or not np.isfinite(q).all():
            raise CommandError(f"arm set-point must be {n} finite joint angles [rad]", q)
        return np.maximum(
            np.minimum(q, self.upper), self.lower
        )  # np.clip's dispatch costs more, every sample

    def command(self, q_set: np.ndarray) -> None:
        """New joint position set-point [rad], clipped into the joint limits."""
        self.q_set = self._checked(q_set)

    def step(self, dt: float) -> None:
        """Advance the servo by dt [s] (semi-implicit Euler, saturated).

        Joint by joint on floats: the very IEEE operations numpy did on the (n,) arrays, in the same
        order (the limits are nonzero, so min/max pick the same numbers), at a third of the cost.
        """
        wn = self.params.bandwidth
        k, c = wn * wn, 2.0 * wn
        q, v, a = [], [], []
        for row in zip(
            self.q_set.tolist(), self.q.tolist(), self.v.tolist(), *self._limits(), strict=True
        ):
            q_set, q_i, v_i, a_max, v_max, lower, upper = row
            a_new = max(min(k * (q_set - q_i) - c * v_i, a_max), -a_max)
            v_new = max(min(v_i + a_new * dt, v_max), -v_max)
            q_new = max(min(q_i + v_new * dt, upper), lower)
            if q_new == lower or q_new == upper:
                v_new = 0.0  # stopped at a joint limit
            q.append(q_new)
            v.append(v_new)
            a.append((v_new - v_i) / dt)
        self.q, self.v, self.a = np.array(q), np.array(v), np.array(a)

    def _limits(self) -> tuple[list[float], list[float], list[float], list[float]]:
        """a_max [rad/s^2], v_max [rad/s], lower, upper [rad] as floats, per joint."""
        return self.a_max.tolist(), self.v_max.tolist(), self.lower.tolist(), self.upper.tolist()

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
