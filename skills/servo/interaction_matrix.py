"""Interaction matrix of 3D points and the camera twist of eq. (4.7).

A point X fixed in the scene, seen from a camera moving with twist (v, ω) expressed in the
camera frame, moves in that frame as Ẋ = −v − ω × X = [−I  [X]×] (v, ω): its interaction
matrix L_X = [−I  [X]×] (3, 6) (Chaumette & Hutchinson 2006, the 3D-point feature of ViSP).
"""

from __future__ import annotations

import numpy as np


def skew(x: np.ndarray) -> np.ndarray:
    """[x]× (3, 3), so [x]× y = x × y."""
    return np.array([[0.0, -x[2], x[1]], [x[2], 0.0, -x[0]], [-x[1], x[0], 0.0]])


def point_interaction_matrix(X: np.ndarray) -> np.ndarray:
    """L_X (3, 6) of one 3D point X (3,) [m] in the camera frame, twist order (v [m/s], ω [rad/s])."""
    return np.hstack([-np.eye(3), skew(X)])


def interaction_matrix(points: np.ndarray) -> np.ndarray:
    """Stacked L (3N, 6) of points (N, 3) [m], rows in the order of points.reshape(-1)."""
    n = len(points)
    L = np.zeros((n, 3, 6))
    L[:, [0, 1, 2], [0, 1, 2]] = -1.0
    x, y, z = points.T
    L[:, 0, 4], L[:, 0, 5], L[:, 1, 3], L[:, 1, 5], L[:, 2, 3], L[:, 2, 4] = (
        -z,
        y,
        z,
        -x,
        -y,
        x,
    )  # [X]x
    return L.reshape(3 * n, 6)


def camera_twist(points: np.ndarray, desired: np.ndarray, gain: float) -> np.ndarray:
    """v_c = −λ L⁺ e (4.7), e = s − s* (4.6); points, desired (N, 3) [m], gain λ [1/s] → (v, ω) (6,).

    The thesis writes L for what is the (pseudo-)inverse of the interaction matrix in ViSP's
    law; L⁺ of the current points is used, which makes ė = −λ e for a rigid motion.
    """
    e = (points - desired).reshape(-1)  # (3N,)
    return -gain * (np.linalg.pinv(interaction_matrix(points)) @ e)


def feature_error(points: np.ndarray, desired: np.ndarray) -> float:
    """RMS distance between current and desired 3D features [m] (per point, so N does not scale it)."""
    return float(np.sqrt(np.mean(np.sum((points - desired) ** 2, axis=1))))
