"""The camera's sensor noise: Gaussian fields drawn once, each frame one of them at a random shift.

A frame's colour is trunc(clip(c + n, 0, 255)) with the grey level c (uint8) and the field's
intensity noise n (float32, one draw for the three channels), summed in float32; its depth is
depth + n_d where a face was, 0 (no return) elsewhere, in float32.

The colour is formed in whole grey levels: c + n = (c + floor n) + frac n, so the sum truncates to
c + floor n unless its float32 rounding carries it up to the next integer, which only a fraction
of n within one float32 step of 1 can do. floor n is kept split into its positive and negative
parts (uint8), two saturating cv2 passes (clip included) instead of four in float32; the few
pixels that may carry are summed in float32 as the formula above says.
"""

from __future__ import annotations

import cv2
import numpy as np

from runner.backends.sim.exceptions import SimParameterError

NOISE_BANK = 4  # pre-drawn noise fields per channel kind
MAX_INTENSITY_NOISE = 200.0  # [grey levels] |n| past this would leave the uint8 split's range


class NoiseBank:
    """Owns one camera's noise fields (h, w) and which pixels of each may carry (see module text).

    Each field is stored tiled twice in each direction: a shifted field is then a view (the same
    values np.roll would copy out), see shifted."""

    def __init__(self, shape: tuple[int, int], rgb_std: float, depth_std: float, rng) -> None:
        self.shape = shape
        fields = (NOISE_BANK, *shape)
        # scaled by their std once (the float32 products a frame would form)
        intensity = rng.standard_normal(fields, dtype=np.float32) * rgb_std
        self._depth = np.tile(rng.standard_normal(fields, dtype=np.float32), (1, 2, 2)) * depth_std
        if not np.all(np.abs(intensity) < MAX_INTENSITY_NOISE):
            raise SimParameterError("camera rgb_noise too large for 8-bit frames", rgb_std)
        whole = np.floor(intensity)
        self._up, self._down = (
            np.stack([_tiled(cv2.merge((f, f, f))) for f in part])
            for part in (np.clip(sign * whole, 0, 255).astype(np.uint8) for sign in (1.0, -1.0))
        )
        # c + n < 512 [grey levels]: float32 steps there are at most 2**-15
        self._carries = [_carrying(field, 2.0**-15) for field in intensity]

    def frame(self, rng, rgb: np.ndarray, depth: np.ndarray, finite: np.ndarray):
        """Noisy copies of a frame's colours (h, w, 3) uint8 and depths (h, w) float32 [m] (inf
        where no face is), at one field taken at random: rgb uint8, depth float32 (0: no return).
        finite (h, w) bool: scratch."""
        h, w = self.shape
        pick, shift_v, shift_u = rng.integers(0, (NOISE_BANK, h, w))
        up, down = (self.shifted(bank[pick], shift_v, shift_u) for bank in (self._up, self._down))
        noisy = cv2.subtract(cv2.add(rgb, up), down)  # saturating: the clip to 0..255
        rows, cols, n = self._carries[pick]
        rows, cols = (rows + shift_v) % h, (cols + shift_u) % w
        summed = rgb[rows, cols].astype(np.float32) + n[:, None]
        noisy[rows, cols] = np.clip(summed, 0, 255).astype(np.uint8)
        d = np.zeros((h, w), dtype=np.float32)
        mask = np.isfinite(depth, out=finite).view(np.uint8)
        cv2.add(depth, self.shifted(self._depth[pick], shift_v, shift_u), dst=d, mask=mask)
        return noisy, d

    def shifted(self, tiled: np.ndarray, shift_v: int, shift_u: int) -> np.ndarray:
        """View (h, w, ...) of a twice-tiled field equal to np.roll(field, (shift_v, shift_u),
        axis=(0, 1))."""
        h, w = self.shape
        return tiled[h - shift_v : 2 * h - shift_v, w - shift_u : 2 * w - shift_u]


def _carrying(field: np.ndarray, step: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Rows, columns (k,) and values (k,) float32 of the field's pixels whose fraction is within
    `step` of 1: the only ones whose float32 sum with a grey level may round up to an integer."""
    rows, cols = np.nonzero(field - np.floor(field) >= np.float32(1.0 - step))  # exact in float32
    return rows, cols, field[rows, cols]


def _tiled(field: np.ndarray) -> np.ndarray:
    """The field (h, w, ...) tiled twice in each direction (2 h, 2 w, ...), as np.tile would."""
    h, w = field.shape[:2]
    out = np.empty((2 * h, 2 * w, *field.shape[2:]), dtype=field.dtype)
    for top in (0, h):
        for left in (0, w):
            out[top : top + h, left : left + w] = field
    return out
