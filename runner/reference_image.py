"""The files of a pre-grasp reference view: an 8-bit RGB PNG and a 16-bit depth PNG beside it.

Depth is stored in DEPTH_UNIT counts, 0 = no return. Kept apart from the capture on the
simulator so that reading a view (the servo) imports no simulator.
"""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

DEPTH_UNIT = 1e-4  # [m] per count of the 16-bit depth PNG: 0.1 mm, up to 6.5 m


def depth_path_for(image: Path) -> Path:
    """The default depth file beside a reference image: images/P_A/top.png -> top.depth.png there."""
    return image.with_name(f"{image.stem}.depth.png")


def depth_counts(depth: np.ndarray) -> np.ndarray:
    """Depth [m] (h, w) as uint16 DEPTH_UNIT counts (0 = no return), the pixels of a depth PNG."""
    counts = np.round(np.nan_to_num(depth) / DEPTH_UNIT)
    return np.clip(counts, 0, np.iinfo(np.uint16).max).astype(np.uint16)


def write_png(path: Path, pixels: np.ndarray) -> None:
    """Pixels (h, w) or (h, w, 3) BGR, uint8 or uint16, as a PNG; OSError when it cannot be written."""
    if not cv2.imwrite(str(path), pixels, [cv2.IMWRITE_PNG_COMPRESSION, 9]):
        raise OSError(f"cannot write {path}")


def write_depth(path: Path, depth: np.ndarray) -> None:
    """Depth [m] (h, w) as a 16-bit PNG in DEPTH_UNIT counts."""
    write_png(path, depth_counts(depth))


def holds(path: Path, pixels: np.ndarray) -> bool:
    """Whether the PNG at `path` holds `pixels` already, to within one count everywhere.

    A render's last count is a rounding that one float ulp flips (another CPU, a float32
    z-buffer), so such a file is the same view: kept, a capture of an unchanged product
    rewrites nothing and leaves the shipped files byte for byte as they are.
    """
    stored = cv2.imread(str(path), cv2.IMREAD_UNCHANGED) if path.is_file() else None
    if stored is None or stored.shape != pixels.shape or stored.dtype != pixels.dtype:
        return False
    return int(np.abs(stored.astype(np.int32) - pixels).max(initial=0)) <= 1


def store_png(path: Path, pixels: np.ndarray) -> bool:
    """Write `pixels` as a PNG at `path` unless it `holds` them already; whether it wrote."""
    if holds(path, pixels):
        return False
    path.parent.mkdir(parents=True, exist_ok=True)
    write_png(path, pixels)
    return True


def read_depth(path: Path) -> np.ndarray:
    """Depth [m] float32 (h, w) from a 16-bit PNG written by write_depth."""
    counts = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if counts is None or counts.dtype != np.uint16 or counts.ndim != 2:
        raise OSError(f"{path} is not a 16-bit single-channel depth PNG")
    return (counts.astype(np.float32) * DEPTH_UNIT).astype(np.float32)
