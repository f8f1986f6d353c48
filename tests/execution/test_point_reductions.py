"""The inspection's per-row and per-column reductions by columns give numpy's reductions' numbers."""

from __future__ import annotations

import warnings

import numpy as np

from runner.execution.placement_inspection import bounds, row_norms, segments_crossing


def test_row_norms_and_bounds_are_numpys_bit_for_bit() -> None:
    rng = np.random.default_rng(10)
    v = rng.standard_normal((200_000, 3)) * rng.choice([1e-3, 1.0, 1e3], (200_000, 1))
    assert row_norms(v).tobytes() == np.linalg.norm(v, axis=1).tobytes()
    low, high = bounds(v)
    assert low.tobytes() == v.min(axis=0).tobytes() and high.tobytes() == v.max(axis=0).tobytes()


def test_segments_crossing_is_the_nan_aware_slab_test() -> None:
    rng = np.random.default_rng(11)
    T = np.eye(4)
    T[:3, :3] = np.linalg.qr(rng.standard_normal((3, 3)))[0]
    T[:3, 3] = [0.5, 0.1, 0.3]
    half, start = np.array([0.05, 0.1, 0.2]), np.array([0.0, 0.0, 0.4])
    ends = rng.uniform(-0.5, 1.5, (5000, 3))
    ends[:50] = start  # zero-length segments: NaN slabs
    origin = (start - T[:3, 3]) @ T[:3, :3]
    ray = (ends - T[:3, 3]) @ T[:3, :3] - origin
    with np.errstate(divide="ignore", invalid="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN rows
        t1, t2 = (-half - origin) / ray, (half - origin) / ray
        t_in = np.nanmax(np.minimum(t1, t2), axis=1)
        t_out = np.nanmin(np.maximum(t1, t2), axis=1)
    want = (t_in < t_out) & (t_out > 0.0) & (t_in < 1.0)
    got = segments_crossing(start, ends, T, half)
    assert np.array_equal(got, want) and want.any() and not want.all()
