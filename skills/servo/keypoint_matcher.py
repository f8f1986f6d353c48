"""ORB keypoints matched between a current and a reference image: ratio test, RANSAC homography."""

from __future__ import annotations

from typing import NamedTuple

import cv2
import numpy as np

# OpenCV places pixel centres at integer coordinates, the simulated camera (and the pinhole
# model of Intrinsics) at i + 0.5: the offset converts keypoint coordinates to the latter.
PIXEL_CENTRE = 0.5


class Features(NamedTuple):
    """Keypoints of one image: pixel coordinates (N, 2) [px] (pixel i spans [i, i+1)), descriptors (N, 32)."""

    pixels: np.ndarray
    descriptors: np.ndarray | None


class Matches(NamedTuple):
    """Corresponding pixels [px], current (N, 2) and reference (N, 2), in matched order, and which
    reference keypoint each match is (N,) int (rows of the reference Features)."""

    current: np.ndarray
    reference: np.ndarray
    reference_index: np.ndarray


class Window(NamedTuple):
    """Pixel rectangle [left, right) x [top, bottom) [px] of an image."""

    left: int
    top: int
    right: int
    bottom: int

    @staticmethod
    def around(pixels: np.ndarray, margin: float, width: int, height: int) -> Window:
        """The box of pixels (N, 2) [px], grown by margin [px] and clipped to a width x height image."""
        lo = np.maximum(np.floor(pixels.min(0) - margin), 0).astype(int)
        hi = np.minimum(np.ceil(pixels.max(0) + margin), (width, height)).astype(int)
        return Window(int(lo[0]), int(lo[1]), int(hi[0]), int(hi[1]))


def grey(rgb: np.ndarray) -> np.ndarray:
    """Grey uint8 (h, w) of an RGB uint8 image (h, w, 3), or of a window's view of one (cv2 reads
    its row stride: no contiguous copy first)."""
    return cv2.cvtColor(rgb, cv2.COLOR_RGB2GRAY)


class KeypointMatcher:
    """Owns one ORB detector; matches by brute force on Hamming distances."""

    def __init__(self, features: int = 1500, ratio: float = 0.8) -> None:
        self.ratio = ratio
        self._orb = cv2.ORB_create(nfeatures=features)

    def detect(self, rgb: np.ndarray, window: Window | None = None) -> Features:
        """ORB keypoints and descriptors of an RGB image, or of its window only (pixels in the image's frame)."""
        left, top = (0, 0) if window is None else (window.left, window.top)
        if window is not None:  # grey is per pixel: the window's grey is the grey image's window
            rgb = rgb[window.top : window.bottom, window.left : window.right]
        keypoints, descriptors = self._orb.detectAndCompute(grey(rgb), None)
        # KeyPoint.pt is float32: KeyPoint_convert's float32 array holds the same numbers
        corners = np.asarray(cv2.KeyPoint_convert(keypoints), dtype=float).reshape(-1, 2)
        return Features(corners + PIXEL_CENTRE + (left, top), descriptors)

    def match(self, current: Features, reference: Features) -> Matches:
        """Matches that pass Lowe's ratio test (best distance < ratio × second best)."""
        if (
            current.descriptors is None
            or reference.descriptors is None
            or len(reference.pixels) < 2
        ):
            return Matches(np.zeros((0, 2)), np.zeros((0, 2)), np.zeros(0, dtype=int))
        # The two nearest reference descriptors of each current one as arrays: the distances and
        # indices of BFMatcher.knnMatch(k=2) without its per-match Python objects (half the time).
        distance, nearest = cv2.batchDistance(
            current.descriptors, reference.descriptors, cv2.CV_32S, normType=cv2.NORM_HAMMING, K=2
        )
        good = np.flatnonzero(distance[:, 0] < self.ratio * distance[:, 1])
        ref = nearest[good, 0].astype(int)
        return Matches(current.pixels[good], reference.pixels[ref], ref)


def fit_homography(
    matches: Matches, threshold: float = 3.0
) -> tuple[np.ndarray | None, np.ndarray]:
    """H (3,3) with current ~ H reference by RANSAC (threshold [px]), and the inlier mask (N,) bool."""
    if len(matches.current) < 4:
        return None, np.zeros(len(matches.current), dtype=bool)
    H, mask = cv2.findHomography(matches.reference, matches.current, cv2.RANSAC, threshold)
    inliers = (
        mask.ravel().astype(bool)
        if mask is not None
        else np.zeros(len(matches.current), dtype=bool)
    )
    return H, inliers
