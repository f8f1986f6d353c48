"""One step of 3D-point visual servoing: a camera frame in, the camera twist of (4.7) out."""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from runner.api import RGBDImage
from skills.servo.interaction_matrix import camera_twist, feature_error
from skills.servo.keypoint_matcher import KeypointMatcher, Window
from skills.servo.point_lifting import lift
from skills.servo.reference_view import ReferenceView
from skills.servo.rigid_fit import ransac_rigid

# [px] around the last inliers: ORB's 31 px border, where it detects nothing, plus what the
# saturated twist moves the product in a 10 Hz loop (5 mm and 0.03 rad, ~12 + 18 px at 0.25 m)
TRACK_MARGIN = 64


@dataclass(frozen=True)
class PointServoSettings:
    """gain λ [1/s] of (4.7); fewest 3D matches; RANSAC threshold [m]; twist limits [m/s], [rad/s];
    ORB keypoints per image (OpenCV's default 500: the shipped products' views have 1200 at 1500,
    and matching costs their product, 19 ms a frame for tea_box; at 500 each product still
    converges under 1 mm in one run from 1 cm / 2 deg and from 3.8 cm, bench/bench_perception.py)."""

    gain: float = 0.8
    min_keypoints: int = 8
    inlier_threshold: float = 0.004
    max_speed: float = 0.05
    max_rate: float = 0.3
    features: int = 500


class ServoStep(NamedTuple):
    """Camera twist (v, ω) (6,) [m/s, rad/s] in the optical frame; feature error [m] (NaN when lost);
    matched 3D keypoints used; T_current_reference (4, 4): the reference camera in the current one;
    pixels (keypoints, 2) [px]: where the used keypoints are in the current image."""

    twist: np.ndarray
    error: float
    keypoints: int
    T_current_reference: np.ndarray | None
    pixels: np.ndarray = np.zeros((0, 2))


def saturate(twist: np.ndarray, max_speed: float, max_rate: float) -> np.ndarray:
    """The twist scaled down as a whole (its direction kept) until |v| ≤ max_speed and |ω| ≤ max_rate."""
    scale = min(
        1.0,
        max_speed / max(np.linalg.norm(twist[:3]), 1e-12),
        max_rate / max(np.linalg.norm(twist[3:]), 1e-12),
    )
    return twist * scale


class PointServo:
    """Matches each frame against the reference view; owns the matcher, the reference features, the RNG,
    and the window (the product's pixels last seen, grown) the next frame is searched in.

    Like ViSP's keypoint tracker (4.3.1: it "recognizes useful points and tracks them in subsequent
    images"), a frame is searched where the matched keypoints were in the last one, the whole
    image again once a frame is lost: a fifth of the pixels for ORB to search."""

    def __init__(
        self, reference: ReferenceView, settings: PointServoSettings, seed: int = 0
    ) -> None:
        self.reference, self.settings = reference, settings
        self.matcher = KeypointMatcher(settings.features)
        self.reference_features = self.matcher.detect(reference.rgb)
        # s* of every reference keypoint, lifted once: a frame's matches pick theirs by index
        self.reference_points = lift(
            self.reference_features.pixels, reference.depth, reference.intrinsics
        )
        self.rng = np.random.default_rng(seed)
        self.window: Window | None = None  # None: search the whole image

    def step(self, image: RGBDImage) -> ServoStep:
        """s from the current frame, s* from the reference, e = s − s* (4.6), v_c = −λ L⁺ e (4.7)."""
        matches = self.matcher.match(
            self.matcher.detect(image.rgb, self.window), self.reference_features
        )
        cur = lift(matches.current, image.depth, image.intrinsics)
        ref_points, ref_valid = (a[matches.reference_index] for a in self.reference_points)
        both = cur.valid & ref_valid
        s, s_star = cur.points[both], ref_points[both]
        fit = ransac_rigid(s_star, s, self.settings.inlier_threshold, self.rng)
        found = 0 if fit is None else int(fit.inliers.sum())
        if found < self.settings.min_keypoints:
            self.window = None
            return ServoStep(np.zeros(6), float("nan"), found, None)
        size = image.intrinsics
        pixels = matches.current[both][fit.inliers]
        self.window = Window.around(pixels, TRACK_MARGIN, size.width, size.height)
        s, s_star = s[fit.inliers], s_star[fit.inliers]
        twist = camera_twist(s, s_star, self.settings.gain)
        return ServoStep(
            saturate(twist, self.settings.max_speed, self.settings.max_rate),
            feature_error(s, s_star),
            found,
            fit.T,
            pixels,
        )
