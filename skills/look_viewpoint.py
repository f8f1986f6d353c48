"""Where the eye-in-hand camera may look at a placed product from: viewpoints on the target.

A viewpoint is an optical frame T_world_camera (4, 4) [m]. The candidates, in the order a look
tries them: the camera as it is oriented, its optical axis through the centre of the product
standing upright at its target (the hand only translates); the camera where it is (no move);
the camera turned by the smallest rotation that aims it at the centre from where it is; then
aimed from the target's front at rising elevations, up to straight above (a front view into a
facing, a steep one onto an open board). Whatever way the hand holds the camera after a release
(a front grasp looks into the shelf, a top grasp looks down), one of them sees the target. A
viewpoint counts only when it sees the product's corners: in the image with VIEW_MARGIN around
them, and along lines of sight that miss every fixture box (a board above or a side panel would
hide the product).
"""

from __future__ import annotations

import numpy as np

from runner.api.config import Box, CameraConfig
from runner.api.failures import TargetArea, box_corners_world, segments_crossing

ELEVATIONS = np.radians([0.0, 30.0, 60.0, 90.0])  # front views' elevations above the board [rad]
SIGHT_MARGIN = 0.01  # the corners sighted lie this far inside the product's box [m]
VIEW_MARGIN = 0.03  # the image holds the product's box grown by this on each side [m]


def target_centre(area: TargetArea) -> np.ndarray:
    """World point (3,) [m]: the centre of the product standing upright at its target."""
    T = area.T_world_target
    return T[:3, 3] + T[:3, 2] * area.size[2] / 2


def rotation_between(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The smallest rotation (3, 3) taking unit vector a (3,) to unit vector b (3,)."""
    axis, cos = np.cross(a, b), float(a @ b)
    if np.linalg.norm(axis) < 1e-9:
        if cos > 0.0:
            return np.eye(3)
        perpendicular = np.cross(a, [1.0, 0.0, 0.0] if abs(a[0]) < 0.9 else [0.0, 1.0, 0.0])
        axis, cos = perpendicular / np.linalg.norm(perpendicular), -1.0
        return 2.0 * np.outer(axis, axis) - np.eye(3)
    K = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    return np.eye(3) + K + K @ K / (1.0 + cos)


def view_directions(T_world_camera: np.ndarray, area: TargetArea) -> list[np.ndarray]:
    """Unit vectors (3,) from the target's centre towards the eye, in the order tried: against the
    optical axis as it is, towards the camera as it is, then the target's front at ELEVATIONS."""
    offset = T_world_camera[:3, 3] - target_centre(area)
    front, up = area.T_world_target[:3, 0], np.array([0.0, 0.0, 1.0])
    directions = [-T_world_camera[:3, 2]]
    if np.linalg.norm(offset) > 1e-6:
        directions.append(offset / np.linalg.norm(offset))
    return directions + [np.cos(e) * front + np.sin(e) * up for e in ELEVATIONS]


def aimed(
    T_world_camera: np.ndarray, direction: np.ndarray, centre: np.ndarray, distance: float
) -> np.ndarray:
    """The camera frame (4, 4) turned by the smallest rotation to look along -direction (3,), its
    eye `distance` [m] from `centre` (3,) along `direction`."""
    R = T_world_camera[:3, :3]
    T = np.eye(4)
    T[:3, :3] = rotation_between(R[:, 2], -direction) @ R
    T[:3, 3] = centre + distance * direction
    return T


def viewpoints(
    T_world_camera: np.ndarray, area: TargetArea, distances: list[float]
) -> list[np.ndarray]:
    """Optical frames (4, 4) in the order tried: aimed at the target's centre along the optical
    axis at each of `distances` [m] (farthest first), T_world_camera itself, then aimed from the
    other view directions at each distance."""
    centre = target_centre(area)
    own, *others = view_directions(T_world_camera, area)
    return (
        [aimed(T_world_camera, own, centre, r) for r in distances]
        + [T_world_camera]
        + [aimed(T_world_camera, d, centre, r) for d in others for r in distances]
    )


def target_corners(area: TargetArea, horizontal: float, vertical: float = 0.0) -> np.ndarray:
    """The corners (8, 3) [m] of the product's box upright at its target, grown by `horizontal`
    [m] on each side and `vertical` [m] at the bottom and top (< 0: shrunk)."""
    T = area.T_world_target.copy()
    T[:3, 3] -= T[:3, 2] * vertical
    return box_corners_world(
        T, np.asarray(area.size) + 2.0 * np.array([horizontal, horizontal, vertical])
    )


def in_image(T_world_camera: np.ndarray, points: np.ndarray, camera: CameraConfig) -> bool:
    """Whether every point (n, 3) [m] lies in front of the camera and projects into its image."""
    p = (points - T_world_camera[:3, 3]) @ T_world_camera[:3, :3]
    if np.any(p[:, 2] <= 0.0):
        return False
    u, v = camera.fx * p[:, 0] / p[:, 2] + camera.cx, camera.fy * p[:, 1] / p[:, 2] + camera.cy
    return bool(np.all((u >= 0) & (u <= camera.width) & (v >= 0) & (v <= camera.height)))


def in_sight(p_world_eye: np.ndarray, corners: np.ndarray, boxes: list[Box]) -> bool:
    """Whether the eye at p_world_eye (3,) [m] sees every corner (n, 3) past every fixture box."""
    return not any(
        segments_crossing(p_world_eye, corners, box.T_world_box, np.asarray(box.size) / 2).any()
        for box in boxes
    )


def sees_target(
    T_world_camera: np.ndarray, area: TargetArea, boxes: list[Box], camera: CameraConfig
) -> bool:
    """Whether the camera at T_world_camera (4, 4) sees the whole product upright at its target:
    the box grown by VIEW_MARGIN in the image (a product landed or pushed that far off is too),
    the corners of the box shrunk by SIGHT_MARGIN past every fixture."""
    return in_image(T_world_camera, target_corners(area, VIEW_MARGIN), camera) and in_sight(
        T_world_camera[:3, 3], target_corners(area, -SIGHT_MARGIN, -SIGHT_MARGIN), boxes
    )
