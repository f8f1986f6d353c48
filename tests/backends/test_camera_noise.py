"""The camera's noise bank: its whole-grey-level path gives the float32 formula's frames."""

from __future__ import annotations

import numpy as np

from runner.backends.sim.camera import CameraParams
from runner.backends.sim.camera_noise import NOISE_BANK, NoiseBank


def formula(rgb, depth, intensity, range_noise, pick, shift_v, shift_u):
    """The noisy frame as the module text defines it, in float32 with np.roll."""
    shift = (shift_v, shift_u)
    n = np.roll(intensity[pick], shift, axis=(0, 1))
    noisy = np.clip(rgb.astype(np.float32) + n[..., None], 0, 255).astype(np.uint8)
    d = np.zeros(depth.shape, dtype=np.float32)
    np.add(depth, np.roll(range_noise[pick], shift, axis=(0, 1)), out=d, where=np.isfinite(depth))
    return noisy, d


def test_frames_are_the_float32_formulas_including_the_pixels_that_carry() -> None:
    p = CameraParams()
    shape = (p.height, p.width)
    bank = NoiseBank(shape, p.rgb_noise, p.depth_noise, np.random.default_rng(3))
    fields = np.random.default_rng(3)  # the same draws, made here by the formula's reading
    intensity = fields.standard_normal((NOISE_BANK, *shape), dtype=np.float32) * p.rgb_noise
    range_noise = fields.standard_normal((NOISE_BANK, *shape), dtype=np.float32) * p.depth_noise
    images, frames = np.random.default_rng(4), np.random.default_rng(5)
    finite, carried = np.empty(shape, dtype=bool), 0
    for level in range(0, 256, 5):  # every part of the grey range, saturation included
        rgb = np.clip(images.integers(-8, 9, (*shape, 3)) + level, 0, 255).astype(np.uint8)
        depth = np.where(images.random(shape) < 0.3, np.inf, 0.5).astype(np.float32)
        drawn = np.random.default_rng(frames.integers(1 << 30))
        state = drawn.bit_generator.state
        noisy, d = bank.frame(drawn, rgb, depth, finite)
        drawn.bit_generator.state = state
        pick, shift_v, shift_u = drawn.integers(0, (NOISE_BANK, *shape))
        want_rgb, want_depth = formula(rgb, depth, intensity, range_noise, pick, shift_v, shift_u)
        assert noisy.tobytes() == want_rgb.tobytes()
        assert d.tobytes() == want_depth.tobytes()
        n = np.roll(intensity[pick], (shift_v, shift_u), axis=(0, 1))[..., None]
        whole = np.clip(rgb + np.floor(n), 0, 255).astype(np.uint8)
        carried += int(np.count_nonzero(whole != want_rgb))
    assert carried > 0  # the float32 rounding did carry some sums: the fix-up was exercised
