"""Rigid transform between two 3D point sets: Kabsch's SVD fit inside a seeded RANSAC.

The object is rigid, so its keypoints seen from two camera poses differ by one rigid
transform; matches that disagree with it are wrong, and the transform itself is the relative
pose of the two views (4.3.1: "the relative pose between the camera and the object is known").
Hand-written rather than scipy's `Rotation.align_vectors`: all RANSAC hypotheses are fitted
in one batched SVD, two orders of magnitude faster than one library call per sample.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

MIN_SAMPLE = 3


class RigidFit(NamedTuple):
    """T_dst_src (4, 4) with dst ≈ R src + t, the inlier mask (N,) bool and the inliers' RMS residual [m]."""

    T: np.ndarray
    inliers: np.ndarray
    rms: float


def kabsch(src: np.ndarray, dst: np.ndarray) -> np.ndarray:
    """Least-squares T (..., 4, 4) with dst ≈ R src + t for point sets (..., N, 3), N ≥ 3 (Kabsch 1976)."""
    c_src, c_dst = src.mean(-2, keepdims=True), dst.mean(-2, keepdims=True)
    H = np.swapaxes(src - c_src, -1, -2) @ (dst - c_dst)  # (..., 3, 3)
    U, _, Vt = np.linalg.svd(H)
    d = np.sign(np.linalg.det(np.swapaxes(Vt, -1, -2) @ np.swapaxes(U, -1, -2)))
    D = np.zeros(H.shape)
    D[..., 0, 0] = D[..., 1, 1] = 1.0
    D[..., 2, 2] = d  # no reflections
    R = np.swapaxes(Vt, -1, -2) @ D @ np.swapaxes(U, -1, -2)
    T = np.zeros(H.shape[:-2] + (4, 4))
    T[..., :3, :3] = R
    T[..., :3, 3] = c_dst[..., 0, :] - (R @ c_src[..., 0, :, None])[..., 0]
    T[..., 3, 3] = 1.0
    return T


def residuals(T: np.ndarray, src: np.ndarray, dst: np.ndarray) -> np.ndarray:
    """|dst - (R src + t)| per point (..., N) [m] for transforms T (..., 4, 4)."""
    moved = src @ np.swapaxes(T[..., :3, :3], -1, -2) + T[..., None, :3, 3]
    return np.linalg.norm(dst - moved, axis=-1)


def ransac_rigid(src: np.ndarray, dst: np.ndarray, threshold: float, rng: np.random.Generator,
                 iterations: int = 200) -> RigidFit | None:
    """Largest consensus of minimal 3-point Kabsch fits (threshold [m]), refitted on its inliers; None if N < 3."""
    n = len(src)
    if n < MIN_SAMPLE:
        return None
    samples = np.argsort(rng.random((iterations, n)), axis=1)[:, :MIN_SAMPLE]  # (K, 3) distinct indices
    hypotheses = kabsch(src[samples], dst[samples])  # (K, 4, 4)
    counts = (residuals(hypotheses, src[None], dst[None]) < threshold).sum(1)
    inliers = residuals(hypotheses[int(np.argmax(counts))], src, dst) < threshold
    for _ in range(2):  # refit on the consensus, then re-gate once with the better transform
        if inliers.sum() < MIN_SAMPLE:
            return None
        T = kabsch(src[inliers], dst[inliers])
        inliers = residuals(T, src, dst) < threshold
    if inliers.sum() < MIN_SAMPLE:
        return None
    return RigidFit(T, inliers, float(np.sqrt(np.mean(residuals(T, src[inliers], dst[inliers]) ** 2))))
