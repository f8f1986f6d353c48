"""The 3D-point interaction matrix and the twist of eq. (4.7)."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from skills.servo.interaction_matrix import (
    camera_twist,
    feature_error,
    interaction_matrix,
    point_interaction_matrix,
)

RNG_SEED = 3


def points_in_view(rng: np.random.Generator, n: int = 20) -> np.ndarray:
    """Points (n, 3) [m] 0.1-0.3 m in front of the camera."""
    return np.column_stack(
        [rng.uniform(-0.05, 0.05, n), rng.uniform(-0.05, 0.05, n), rng.uniform(0.1, 0.3, n)]
    )


def seen_after(points: np.ndarray, twist: np.ndarray, dt: float) -> np.ndarray:
    """Points fixed in the scene, in the camera frame after the camera moved by exp(twist dt) (body twist)."""
    T = pin.exp6(pin.Motion(twist * dt)).homogeneous
    T_inv = np.linalg.inv(T)
    return points @ T_inv[:3, :3].T + T_inv[:3, 3]


def test_interaction_matrix_matches_finite_differences_of_a_moving_camera():
    """Ṡ = L v: the stacked L predicts the points' motion for an arbitrary camera twist."""
    rng = np.random.default_rng(RNG_SEED)
    points, twist, dt = points_in_view(rng), rng.normal(0, 0.2, 6), 1e-6
    numeric = (seen_after(points, twist, dt) - points).reshape(-1) / dt
    assert np.allclose(interaction_matrix(points) @ twist, numeric, atol=1e-6)


def test_stacked_matrix_is_the_points_matrices_in_order():
    points = points_in_view(np.random.default_rng(RNG_SEED), 4)
    stacked = np.vstack([point_interaction_matrix(X) for X in points])
    assert np.array_equal(interaction_matrix(points), stacked)


def test_twist_of_4_7_makes_the_error_decay_exponentially():
    """Closing v = −λ L⁺ e on a rigidly displaced view: e(t) ≈ e(0) exp(−λ t) (4.7)."""
    rng = np.random.default_rng(RNG_SEED)
    desired = points_in_view(rng)
    points = seen_after(
        desired, np.array([0.02, -0.015, 0.03, 0.05, -0.04, 0.08]), 1.0
    )  # 3 cm, ~6 deg off
    gain, dt = 0.8, 1e-3
    e0 = feature_error(points, desired)
    for _ in range(1000):  # 1 s
        points = seen_after(points, camera_twist(points, desired, gain), dt)
    ratio = feature_error(points, desired) / e0
    assert abs(ratio - np.exp(-gain)) < 0.01
