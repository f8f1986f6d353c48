"""Keypoints matched between two views of a planar label recover the homography between them."""

from __future__ import annotations

import cv2
import numpy as np

from skills.servo.keypoint_matcher import KeypointMatcher, fit_homography

from tests.perception.conftest import ROOT


def label_image() -> np.ndarray:
    """A shipped packaging texture as a 480x640 RGB image."""
    bgr = cv2.imread(str(ROOT / "objects" / "textures" / "P_B" / "front.png"))
    return cv2.cvtColor(cv2.resize(bgr, (320, 480)), cv2.COLOR_BGR2RGB)


def test_matched_keypoints_recover_a_known_homography():
    """current ~ H reference: ratio-test matches + RANSAC give H back, ~1 px over the label.

    ORB keypoints have no sub-pixel refinement and come from a 1.2x pyramid, so the median
    transfer error is about a pixel and the worst (at the label's corners, extrapolated) a few.
    """
    reference = np.full((480, 640, 3), 40, np.uint8)
    reference[:, 160:480] = label_image()
    H_true = np.array([[0.95, 0.08, 20.0], [-0.06, 1.02, -15.0], [2e-5, -3e-5, 1.0]])
    current = cv2.warpPerspective(reference, H_true, (640, 480), borderValue=(40, 40, 40))
    matcher = KeypointMatcher()
    matches = matcher.match(matcher.detect(current), matcher.detect(reference))
    H, inliers = fit_homography(matches)
    assert inliers.sum() >= 100
    # OpenCV's pixel centres sit at integers, ours at i + 0.5: compare H in OpenCV's convention.
    shift = np.array([[1, 0, 0.5], [0, 1, 0.5], [0, 0, 1.0]])
    H_cv = np.linalg.inv(shift) @ H @ shift
    grid = np.array([[x, y, 1.0] for x in np.linspace(160, 480, 9) for y in np.linspace(0, 480, 9)]).T
    mapped, expected = H_cv @ grid, H_true @ grid
    gap = np.linalg.norm(mapped[:2] / mapped[2] - expected[:2] / expected[2], axis=0)
    assert np.median(gap) < 1.5
    assert gap.max() < 4.0


def test_unrelated_images_match_almost_nothing():
    """The ratio test rejects ambiguous matches: a blank view keeps none."""
    matcher = KeypointMatcher()
    blank = np.full((480, 640, 3), 90, np.uint8)
    matches = matcher.match(matcher.detect(blank), matcher.detect(label_image()))
    assert len(matches.current) == 0
