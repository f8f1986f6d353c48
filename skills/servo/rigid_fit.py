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
GEMM_ROWS = 128  # points per matrix product in the hypothesis scoring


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


def smallest_three(draws: np.ndarray) -> np.ndarray:
    """Column indices (K, 3) of each row's three smallest draws (K, N), smallest first.

    By three argmins (a fifth of a partial sort's cost); uniform draws have no ties, so they are
    the first three of each row's argsort."""
    draws = draws.copy()
    rows = np.arange(len(draws))
    picks = np.empty((len(draws), MIN_SAMPLE), dtype=np.intp)
    for j in range(MIN_SAMPLE):
        picks[:, j] = nearest = draws.argmin(axis=1)
        draws[rows, nearest] = np.inf
    return picks


def residuals(T: np.ndarray, src: np.ndarray, dst: np.ndarray) -> np.ndarray:
    """|dst - (R src + t)| per point (..., N) [m] for transforms T (..., 4, 4)."""
    moved = src @ np.swapaxes(T[..., :3, :3], -1, -2) + T[..., None, :3, 3]
    return np.linalg.norm(dst - moved, axis=-1)


def _inlier_counts(T: np.ndarray, src: np.ndarray, dst: np.ndarray, threshold: float) -> np.ndarray:
    """Points within threshold [m] of each transform T (K, 4, 4) for point sets (N, 3): counts (K,).

    |d - R s - t|² = |d|² + |s|² + |t|² - 2 d·R s - 2 d·t + 2 t·R s is linear in the features
    (d sᵀ, d, s) of a point: one (N, 15) @ (15, K) product scores all K hypotheses, without the
    (K, N, 3) residual vectors. The rounding it adds (1e-16 m² at half a metre) is far below
    threshold² (1.6e-5 m² at 4 mm)."""
    R, t = T[:, :3, :3], T[:, :3, 3]
    weights = np.concatenate(
        [-2.0 * R.reshape(-1, 9), -2.0 * t, 2.0 * np.einsum("kij,ki->kj", R, t)], axis=1
    ).T
    features = np.concatenate(
        [(dst[:, :, None] * src[:, None, :]).reshape(-1, 9), dst, src], axis=1
    )  # (N, 15)
    base = np.einsum("ni,ni->n", dst, dst) + np.einsum("ni,ni->n", src, src)
    counts = np.zeros(len(T), dtype=int)
    # In row blocks: one product this small is quick, a large one goes multithreaded in BLAS and
    # stalls (30x slower) when the machine's other cores are busy.
    for i in range(0, len(src), GEMM_ROWS):
        squared = (
            features[i : i + GEMM_ROWS] @ weights
            + base[i : i + GEMM_ROWS, None]
            + np.einsum("ki,ki->k", t, t)
        )
        counts += (squared < threshold * threshold).sum(0)
    return counts


def ransac_rigid(
    src: np.ndarray,
    dst: np.ndarray,
    threshold: float,
    rng: np.random.Generator,
    iterations: int = 200,
) -> RigidFit | None:
    """Largest consensus of minimal 3-point Kabsch fits (threshold [m]), refitted on its inliers; None if N < 3."""
    n = len(src)
    if n < MIN_SAMPLE:
        return None
    # (K, 3) distinct indices: the first three of each row's argsort of uniform draws
    samples = smallest_three(rng.random((iterations, n)))
    hypotheses = kabsch(src[samples], dst[samples])  # (K, 4, 4)
    counts = _inlier_counts(hypotheses, src, dst, threshold)
    inliers = residuals(hypotheses[int(np.argmax(counts))], src, dst) < threshold
    for _ in range(2):  # refit on the consensus, then re-gate once with the better transform
        if inliers.sum() < MIN_SAMPLE:
            return None
        T = kabsch(src[inliers], dst[inliers])
        inliers = residuals(T, src, dst) < threshold
    if inliers.sum() < MIN_SAMPLE:
        return None
    return RigidFit(
        T, inliers, float(np.sqrt(np.mean(residuals(T, src[inliers], dst[inliers]) ** 2)))
    )
