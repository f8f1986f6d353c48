"""Joint rates for a frame twist: damped least squares on the frame's Pinocchio Jacobian."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from runner.api.robot_model import Robot


def frame_jacobian(
    robot: Robot, q_arm: np.ndarray, frame: str, reference: pin.ReferenceFrame = pin.LOCAL
) -> np.ndarray:
    """J (6, n) of `frame` w.r.t. the arm joints at q_arm (n,) [rad]; rows (v [m/s], ω [rad/s])."""
    model, data = robot.augmented, robot.data
    q = robot.full_q(q_arm)
    pin.computeJointJacobians(model, data, q)
    pin.updateFramePlacements(model, data)
    J = pin.getFrameJacobian(model, data, model.getFrameId(frame), reference)
    return J[:, robot.index.arm]  # the augmented model has nq == nv: q and v indices coincide


def dls_joint_velocity(J: np.ndarray, twist: np.ndarray, damping: float = 1e-3) -> np.ndarray:
    """q̇ = Jᵀ (J Jᵀ + d² I)⁻¹ twist (n,) [rad/s]: damped least squares, bounded near singularities."""
    return J.T @ np.linalg.solve(J @ J.T + damping**2 * np.eye(J.shape[0]), twist)


def limited_joint_velocity(
    J: np.ndarray,
    twist: np.ndarray,
    q: np.ndarray,
    lower: np.ndarray,
    upper: np.ndarray,
    dt: float,
    margin: float = 0.02,
    damping: float = 1e-3,
) -> np.ndarray:
    """DLS joint rates (n,) [rad/s] that keep q + q̇ dt within [lower + margin, upper − margin] [rad].

    A joint that would cross its limit is taken out of the solution and the twist is shared
    by the others (the redundancy of the 7-joint arm), repeated until no joint crosses: a
    clipped joint would otherwise leave the camera moving in a direction nobody asked for.
    """
    active = np.ones(J.shape[1], dtype=bool)
    q_dot = np.zeros(J.shape[1])
    for _ in range(J.shape[1]):
        q_dot = np.zeros(J.shape[1])
        q_dot[active] = dls_joint_velocity(J[:, active], twist, damping)
        nxt = q + q_dot * dt
        crossing = active & (
            ((nxt > upper - margin) & (q_dot > 0)) | ((nxt < lower + margin) & (q_dot < 0))
        )
        if not crossing.any():
            break
        active &= ~crossing
    return q_dot
