"""Keypoints matched between two views of a planar label recover the homography between them."""

from __future__ import annotations

import cv2
import numpy as np

from skills.servo.keypoint_matcher import KeypointMatcher, Window, fit_homography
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
    grid = np.array(
        [[x, y, 1.0] for x in np.linspace(160, 480, 9) for y in np.linspace(0, 480, 9)]
    ).T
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


def test_keypoints_of_a_window_are_in_the_image_frame():
    """Detected in a window only, the keypoints sit inside it and match the whole image's at the same pixels."""
    image = np.full((480, 640, 3), 40, np.uint8)
    image[:, 160:480] = label_image()
    matcher = KeypointMatcher(500)
    window = Window.around(np.array([[200.0, 100.0], [420.0, 380.0]]), 10.0, 640, 480)
    assert window == Window(190, 90, 430, 390)
    inside = matcher.detect(image, window)
    assert len(inside.pixels) > 100
    assert np.all((inside.pixels >= (190, 90)) & (inside.pixels < (430, 390)))
    matches = matcher.match(inside, matcher.detect(image))
    assert len(matches.current) > 50
    gap = np.linalg.norm(matches.current - matches.reference, axis=1)
    assert np.mean(gap < 1e-6) > 0.15  # full-resolution ones at the very same pixel
    assert np.median(gap) < 1.5  # the others within a pixel of their coarser pyramid level


def test_a_blank_image_or_window_has_no_keypoints_and_no_descriptors():
    """Nothing to detect: (0, 2) pixels and no descriptors, the whole image or a window of it."""
    matcher, blank = KeypointMatcher(), np.full((480, 640, 3), 90, np.uint8)
    for window in (None, Window(100, 50, 400, 300)):
        features = matcher.detect(blank, window)
        assert features.pixels.shape == (0, 2) and features.descriptors is None


def test_keypoints_sit_at_orb_s_corners_moved_to_pixel_centres():
    """detect's pixels are ORB's own keypoint coordinates + 0.5 px (pixel centres at i + 0.5)."""
    image = np.full((480, 640, 3), 40, np.uint8)
    image[:, 160:480] = label_image()
    matcher = KeypointMatcher(500)
    orb = cv2.ORB_create(nfeatures=500).detect(cv2.cvtColor(image, cv2.COLOR_RGB2GRAY), None)
    corners = np.array([k.pt for k in orb], dtype=float)
    np.testing.assert_array_equal(matcher.detect(image).pixels, corners + 0.5)
