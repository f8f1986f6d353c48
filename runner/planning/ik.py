"""Inverse kinematics: damped least squares on Pinocchio frame Jacobians, with random restarts."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from runner.robot import Robot


@dataclass(frozen=True)
class IKSettings:
    """DLS parameters: damping [-], tolerance on |log6| [m, rad], iterations, restarts, distinctness [rad]."""

    damping: float = 1e-4
    tolerance: float = 1e-4
    iterations: int = 80
    restarts: int = 40
    solutions: int = 6
    min_distance: float = 0.4


def _step(robot: Robot, q: np.ndarray, frame_id: int, target: pin.SE3, active: np.ndarray,
          damping: float) -> tuple[np.ndarray, float]:
    """One DLS step on the active coordinates; returns (q_next, |error|)."""
    model, data = robot.augmented, robot.data
    pin.framesForwardKinematics(model, data, q)
    iMd = data.oMf[frame_id].actInv(target)
    err = pin.log6(iMd).vector
    J = pin.computeFrameJacobian(model, data, q, frame_id, pin.LOCAL)[:, active]
    J = -pin.Jlog6(iMd.inverse()) @ J
    dq = -J.T @ np.linalg.solve(J @ J.T + damping * np.eye(6), err)
    q_next = q.copy()
    q_next[active] = np.clip(q[active] + dq, model.lowerPositionLimit[active], model.upperPositionLimit[active])
    return q_next, float(np.linalg.norm(err))


def solve_ik(robot: Robot, frame: str, T_world_target: np.ndarray, q_seed: np.ndarray,
             active: np.ndarray, settings: IKSettings = IKSettings()) -> np.ndarray | None:
    """A configuration (augmented q) placing `frame` at T_world_target, or None if DLS stalls."""
    frame_id = robot.augmented.getFrameId(frame)
    target = pin.SE3(np.asarray(T_world_target, float))
    q = q_seed.copy()
    for _ in range(settings.iterations):
        q, err = _step(robot, q, frame_id, target, active, settings.damping)
        if err < settings.tolerance:
            return q
    return None


def _random_seed(robot: Robot, q_template: np.ndarray, active: np.ndarray, rng: np.random.Generator,
                 attempt: int) -> np.ndarray:
    """Restart seed: alternately near q_template (0.5 rad spread) and uniform within the limits."""
    model = robot.augmented
    lo, hi = model.lowerPositionLimit[active], model.upperPositionLimit[active]
    q = q_template.copy()
    near = q_template[active] + rng.normal(0.0, 0.5, len(active))
    q[active] = np.clip(near, lo, hi) if attempt % 2 else rng.uniform(lo, hi)
    return q


def ik_solutions(robot: Robot, frame: str, T_world_target: np.ndarray, q_template: np.ndarray,
                 active: np.ndarray, rng: np.random.Generator,
                 settings: IKSettings = IKSettings()) -> list[np.ndarray]:
    """Distinct IK solutions (augmented q), the first seeded from q_template, sorted by distance to it."""
    found: list[np.ndarray] = []
    for attempt in range(settings.restarts):
        seed = q_template if attempt == 0 else _random_seed(robot, q_template, active, rng, attempt)
        q = solve_ik(robot, frame, T_world_target, seed, active, settings)
        if q is not None and all(np.linalg.norm(q[active] - f[active]) > settings.min_distance for f in found):
            found.append(q)
        if len(found) >= settings.solutions:
            break
    return sorted(found, key=lambda q: float(np.linalg.norm(q[active] - q_template[active])))
