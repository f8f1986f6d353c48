"""The rigid fit between the two views' 3D keypoints: the outlier gate and the relative pose."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from skills.servo.rigid_fit import kabsch, ransac_rigid, smallest_three


def test_ransac_recovers_the_relative_pose_despite_wrong_matches():
    """30 % of the matches wrong by centimetres: the consensus keeps the others and the true T."""
    rng = np.random.default_rng(5)
    src = rng.uniform(-0.05, 0.05, (60, 3)) + [0, 0, 0.15]
    T_true = pin.exp6(pin.Motion(np.array([0.02, -0.01, 0.03, 0.1, -0.05, 0.2]))).homogeneous
    dst = src @ T_true[:3, :3].T + T_true[:3, 3] + rng.normal(0, 3e-4, (60, 3))
    wrong = rng.choice(60, 18, replace=False)
    dst[wrong] += rng.uniform(0.02, 0.05, (18, 3)) * rng.choice([-1, 1], (18, 3))
    fit = ransac_rigid(src, dst, threshold=0.004, rng=rng)
    assert not fit.inliers[wrong].any()
    assert fit.inliers.sum() == 42
    assert np.abs(fit.T[:3, 3] - T_true[:3, 3]).max() < 5e-4
    assert np.linalg.norm(pin.log3(fit.T[:3, :3].T @ T_true[:3, :3])) < 5e-3


def test_kabsch_is_exact_on_noise_free_points_and_never_reflects():
    rng = np.random.default_rng(6)
    src = rng.normal(size=(10, 3))
    T_true = pin.exp6(pin.Motion(rng.normal(size=6))).homogeneous
    T = kabsch(src, src @ T_true[:3, :3].T + T_true[:3, 3])
    assert np.allclose(T, T_true, atol=1e-10)
    mirrored = src * [1, 1, -1]
    assert np.linalg.det(kabsch(src, mirrored)[:3, :3]) > 0


def test_too_few_points_give_no_fit():
    rng = np.random.default_rng(7)
    assert ransac_rigid(np.zeros((2, 3)), np.zeros((2, 3)), 0.004, rng) is None


def test_three_argmins_are_the_first_three_of_the_argsort():
    draws = np.random.default_rng(8).random((200, 181))
    assert np.array_equal(smallest_three(draws), np.argsort(draws, axis=1)[:, :3])
