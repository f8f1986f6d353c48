"""Pixels lifted to 3D camera-frame points with the depth image: the features s of (4.6)."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from runner.api import Intrinsics


class LiftedPoints(NamedTuple):
    """Points (N, 3) [m] in the optical frame (z forward), and which pixels had a usable depth (N,) bool."""

    points: np.ndarray
    valid: np.ndarray


def window_depth(pixels: np.ndarray, depth: np.ndarray, half: int, max_spread: float) -> np.ndarray:
    """Median depth [m] of the (2 half + 1)² window at each pixel (N,); NaN where empty or across an edge.

    The median beats the per-pixel depth noise; a spread over max_spread [m] means the window
    straddles a depth edge, where no single depth belongs to the keypoint.
    """
    h, w = depth.shape
    if len(pixels) == 0:
        return np.zeros(0)
    cols = np.clip(np.floor(pixels[:, 0]).astype(int), 0, w - 1)
    rows = np.clip(np.floor(pixels[:, 1]).astype(int), 0, h - 1)
    offsets = np.arange(-half, half + 1)
    r = np.clip(rows[:, None, None] + offsets[None, :, None], 0, h - 1)
    c = np.clip(cols[:, None, None] + offsets[None, None, :], 0, w - 1)
    patch = depth[r, c].reshape(len(pixels), -1).astype(float)  # (N, (2 half + 1)^2)
    holes = patch <= 0.0  # 0 = no return
    # Full windows by a partial sort (their odd count makes the median the middle sample, as
    # nanmedian's), windows with holes by the NaN-aware ones: nanmedian on every window was most of the cost.
    middle = patch.shape[1] // 2
    z, spread = np.partition(patch, middle, axis=1)[:, middle], patch.max(1) - patch.min(1)
    partial = holes.any(1)
    if partial.any():
        z[partial], spread[partial] = _nan_window_stats(
            np.where(holes[partial], np.nan, patch[partial])
        )
    z[~(spread <= max_spread)] = np.nan
    return z


def _nan_window_stats(patch: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Median and spread [m] over the non-NaN depths of each window (M, n); NaN for empty windows.

    By one sort of the rows (NaN last): the middle sample of an odd count, the mean of the two
    middle ones of an even count, as np.nanmedian forms them (a tenth of its cost)."""
    ordered = np.sort(patch, axis=1)
    count = np.count_nonzero(~np.isnan(patch), axis=1)
    rows = np.arange(len(patch))
    low, high = (ordered[rows, np.maximum(i, 0)] for i in ((count - 1) // 2, count // 2))
    median = np.where(count % 2 == 1, low, (low + high) / 2)
    spread = ordered[rows, np.maximum(count - 1, 0)] - ordered[:, 0]
    empty = count == 0
    median[empty], spread[empty] = np.nan, np.nan
    return median, spread


def lift(
    pixels: np.ndarray,
    depth: np.ndarray,
    intrinsics: Intrinsics,
    half: int = 2,
    max_spread: float = 0.01,
) -> LiftedPoints:
    """X = z K⁻¹ (u, v, 1) for pixels (N, 2) [px] on a depth image (h, w) [m]."""
    z = window_depth(np.asarray(pixels, float).reshape(-1, 2), depth, half, max_spread)
    x = (pixels[:, 0] - intrinsics.cx) / intrinsics.fx * z
    y = (pixels[:, 1] - intrinsics.cy) / intrinsics.fy * z
    points = np.column_stack([x, y, z])
    return LiftedPoints(np.nan_to_num(points), np.isfinite(z))
