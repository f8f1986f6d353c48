"""Pixels lifted to 3D with the depth image (the features s of (4.6))."""

from __future__ import annotations

import warnings

import numpy as np

from runner.api.observations import Intrinsics
from skills.servo.point_lifting import _nan_window_stats, lift

K = Intrinsics(615.0, 615.0, 320.0, 240.0, 640, 480)


def plane_depth(z0: float, slope: float) -> np.ndarray:
    """Depth [m] of a plane tilted about the camera's y axis, seen at pixel centres (i + 0.5)."""
    u = np.arange(640) + 0.5
    x_over_z = (u - K.cx) / K.fx
    z = z0 / (1.0 - slope * x_over_z)  # plane z = z0 + slope x
    return np.tile(z, (480, 1)).astype(np.float32)


def test_lifted_points_lie_on_the_plane_they_were_seen_on():
    """Within 0.1 mm: the depth is the median of the pixels around the keypoint's, not interpolated."""
    depth = plane_depth(0.2, 0.3)
    pixels = np.array([[100.5, 50.5], [320.5, 240.5], [600.2, 400.7]])
    lifted = lift(pixels, depth, K)
    assert lifted.valid.all()
    X = lifted.points
    assert np.allclose(X[:, 2], 0.2 + 0.3 * X[:, 0], atol=1e-4)
    assert np.allclose(X[:, 0] / X[:, 2], (pixels[:, 0] - K.cx) / K.fx, atol=1e-3)


def test_pixels_without_depth_or_on_a_depth_edge_are_not_lifted():
    depth = plane_depth(0.2, 0.0)
    depth[:, 300:] = 0.35  # a step of 15 cm: a box edge
    depth[:100] = 0.0  # no return
    lifted = lift(np.array([[300.5, 200.5], [50.5, 50.5], [200.5, 200.5]]), depth, K)
    assert lifted.valid.tolist() == [False, False, True]


def test_windows_with_holes_take_nanmedian_and_the_nan_spread_bit_for_bit():
    """The sort-based statistics of windows with holes are np.nanmedian's and nanmax - nanmin's."""
    rng = np.random.default_rng(6)
    for _ in range(200):
        patch = rng.uniform(0.2, 0.5, (int(rng.integers(1, 30)), 25)).astype(np.float32)
        patch = np.where(rng.random(patch.shape) < rng.random(), np.nan, patch.astype(float))
        with warnings.catch_warnings():  # all-NaN windows: NaN, with a warning
            warnings.simplefilter("ignore", RuntimeWarning)
            want = np.nanmedian(patch, axis=1), np.nanmax(patch, axis=1) - np.nanmin(patch, axis=1)
        for got, expected in zip(_nan_window_stats(patch), want):
            assert got.tobytes() == expected.tobytes()
