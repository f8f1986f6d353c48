"""The backend-neutral helpers of the contract's observations (runner/api/observations.py)."""

from __future__ import annotations

import numpy as np
import pytest

from runner.api.observations import FingerWrench, Intrinsics, pad_wrench_on_object


def test_pad_wrench_on_object_is_the_reaction_moved_to_the_grasp_origin() -> None:
    """-(R f), -(R tau) + r x (-(R f)): the per-finger input of (B.6)-(B.7)."""
    rng = np.random.default_rng(4)
    angle = 0.7
    T = np.eye(4)
    T[:3, :3] = [[1, 0, 0], [0, np.cos(angle), -np.sin(angle)], [0, np.sin(angle), np.cos(angle)]]
    T[:3, 3] = [0.01, -0.02, 0.03]
    wrench = FingerWrench(rng.normal(size=3), rng.normal(size=3), "tactile_left", 0.0)
    force, torque = pad_wrench_on_object(wrench, T)
    expected_force = -(T[:3, :3] @ wrench.force)
    assert np.allclose(force, expected_force)
    assert np.allclose(torque, -(T[:3, :3] @ wrench.torque) + np.cross(T[:3, 3], expected_force))


def test_finger_wrench_names_the_thesis_components() -> None:
    w = FingerWrench(np.array([0.1, -0.2, 5.0]), np.array([0.0, 0.0, 0.02]), "tactile_right", 1.0)
    assert w.f_n == 5.0 and w.tau_n == 0.02 and np.allclose(w.f_t, [0.1, -0.2])


def test_intrinsics_matrix() -> None:
    K = Intrinsics(600.0, 610.0, 320.0, 240.0, 640, 480).matrix()
    assert K[0, 0] == 600.0 and K[1, 1] == 610.0 and K[:2, 2] == pytest.approx([320.0, 240.0])
