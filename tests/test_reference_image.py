"""Reference-view files are written only when the view changed by more than its last count."""

from __future__ import annotations

import numpy as np

from runner.reference_image import depth_counts, read_depth, store_png, write_png


def view(seed: int = 3) -> np.ndarray:
    """A 16-bit depth image in counts (48, 64), seeded."""
    return np.random.default_rng(seed).integers(500, 5000, (48, 64)).astype(np.uint16)


def test_a_view_within_one_count_of_the_stored_file_keeps_the_file_byte_for_byte(tmp_path):
    path = tmp_path / "top.depth.png"
    stored = view()
    write_png(path, stored)
    before = (path.read_bytes(), path.stat().st_mtime_ns)
    flipped = stored.copy()
    flipped[::7, ::5] += 1  # a rounding flipped by a float ulp
    flipped[3, 4] -= 1
    assert store_png(path, flipped) is False
    assert (path.read_bytes(), path.stat().st_mtime_ns) == before


def test_a_view_two_counts_off_anywhere_is_written(tmp_path):
    path = tmp_path / "top.depth.png"
    write_png(path, view())
    changed = view()
    changed[10, 20] += 2
    assert store_png(path, changed) is True
    assert (read_depth(path)[10, 20] / 1e-4).round() == changed[10, 20]


def test_a_missing_file_or_another_shape_or_depth_of_pixel_is_written(tmp_path):
    path = tmp_path / "sub" / "front.png"
    rgb = np.random.default_rng(4).integers(0, 255, (48, 64, 3)).astype(np.uint8)
    assert store_png(path, rgb) is True  # the folder is made too
    assert store_png(path, rgb) is False
    assert store_png(path, rgb[:, :32]) is True
    assert store_png(path, rgb[:, :32].astype(np.uint16)) is True


def test_depth_counts_are_tenths_of_a_millimetre_and_no_return_is_zero():
    counts = depth_counts(np.array([[0.12346, 0.12344, np.nan, 0.0, 9.0]], dtype=np.float32))
    assert counts.dtype == np.uint16 and counts.tolist() == [[1235, 1234, 0, 0, 65535]]
