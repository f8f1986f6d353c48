"""Interpolated grasp-frame moves (4.8): linear in translation, slerp in rotation, IK along the way."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from runner.execution.joint_reference import spline_state
from runner.execution.timed_cartesian_move import interpolate_poses, interpolated_move, time_law
from runner.robot import Robot
from tests.shipped import shipped_robot


@pytest.fixture(scope="module")
def robot() -> Robot:
    return shipped_robot()


def _pose(rotvec, p) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = Rotation.from_rotvec(rotvec).as_matrix()
    T[:3, 3] = p
    return T


def test_the_time_law_starts_and_ends_at_rest() -> None:
    tau, h = np.array([0.0, 1.0]), 1e-4
    assert np.allclose(time_law(tau), [0.0, 1.0])
    assert np.allclose((time_law(tau + h) - time_law(tau - h)) / (2 * h), 0.0, atol=1e-6)


def test_translation_is_linear_and_rotation_is_the_slerp_between_the_poses() -> None:
    A, B = _pose([0.0, 0.0, 0.0], [0.1, 0.0, 0.3]), _pose([0.0, 0.0, 1.2], [0.3, 0.2, 0.5])
    poses = interpolate_poses(A, B, np.array([0.25, 0.5]))
    assert np.allclose(poses[0][:3, 3], A[:3, 3] + 0.25 * (B[:3, 3] - A[:3, 3]))
    assert np.allclose(Rotation.from_matrix(poses[1][:3, :3]).as_rotvec(), [0.0, 0.0, 0.6])


def test_the_joint_path_puts_the_grasp_frame_on_the_interpolated_poses(robot) -> None:
    q0 = np.array([0.0, 0.35, 0.0, -1.45, 0.0, 1.2, 0.0])
    T0 = robot.T_world_grasp(q0)
    goal = T0 @ _pose([0.0, 0.2, 0.0], [0.05, 0.03, -0.02])
    move = interpolated_move(robot, q0, goal, speed=0.05, angular_speed=0.5)
    assert np.allclose(robot.T_world_grasp(move.q[-1]), goal, atol=1e-3)
    s = time_law(move.t / move.duration)
    expected = interpolate_poses(T0, goal, s)
    for q, T in zip(move.q[::7], expected[::7]):
        assert np.allclose(robot.T_world_grasp(q)[:3, 3], T[:3, 3], atol=1e-3)


def test_the_hint_steers_the_redundant_arm_towards_the_planned_configuration(robot) -> None:
    """Same Cartesian move, two self-motions: the hint picks the one the plan expects."""
    q0 = np.array([0.0, 0.35, 0.0, -1.45, 0.0, 1.2, 0.0])
    goal = robot.T_world_grasp(q0) @ _pose([0.0, 0.0, 0.0], [0.0, 0.0, 0.05])
    plain = interpolated_move(robot, q0, goal, 0.05, 0.5)
    hint = plain.q[-1] + np.array([0.3, 0.0, -0.3, 0.0, 0.2, 0.0, 0.0])
    steered = interpolated_move(robot, q0, goal, 0.05, 0.5, q_hint=hint)
    assert np.allclose(robot.T_world_grasp(steered.q[-1]), goal, atol=1e-3)
    assert np.linalg.norm(steered.q[-1] - hint) < 0.5 * np.linalg.norm(plain.q[-1] - hint)


def test_one_lookup_spline_state_is_the_spline_and_its_derivatives(robot) -> None:
    q0 = np.array([0.0, 0.35, 0.0, -1.45, 0.0, 1.2, 0.0])
    move = interpolated_move(
        robot, q0, robot.T_world_grasp(q0) @ _pose([0.1, 0.0, 0.0], [0.03, 0.0, 0.0]), 0.05, 0.5
    )
    for t in np.linspace(0.0, move.duration, 17):
        state = spline_state(move.spline, float(t))
        assert np.allclose(state.q, move.spline(t)) and np.allclose(state.qd, move.spline(t, 1))
        assert np.allclose(state.qdd, move.spline(t, 2))
