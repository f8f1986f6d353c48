"""The sensors of an executed job in the recording: the eye-in-hand camera as a pinhole with
RGB and depth where it stood, the product's reference view, the pads' forces as arrows.

Poses come from the measured arm through the robot model (runner.robot.Robot), so the camera
and the pads sit where the URDF tree draws them.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import rerun as rr

from runner.api.observations import RGBDImage
from runner.recording import Recording, pose_columns, resample, time_index
from runner.recording_blueprint import CAMERA, REFERENCE, WRENCHES

FORCE_SCALE = 0.01  # [m/N]: an arrow 1 cm long per newton
JPEG_QUALITY = 90  # the colour images, compressed: a tenth of the raw size
DEPTH_UNITS = 1000.0  # depth stored as uint16 millimetres [units per m], 0 = no return
KEYPOINTS = f"{CAMERA}/keypoints"
KEYPOINT_COLOR = (255, 200, 0, 255)
FINGER_COLORS = {"left": (230, 80, 200, 255), "right": (80, 200, 230, 255)}


def arm_at(t: np.ndarray, q: np.ndarray, time: float) -> np.ndarray:
    """The arm sample (n,) [rad] of q (m, n) at the last trace time t (m,) [s] not after `time`."""
    return q[max(0, int(np.searchsorted(t, time, side="right")) - 1)]


def log_camera_poses(rec: Recording, times: np.ndarray, T_world_camera: list[np.ndarray]) -> None:
    """The camera's optical frame over time (m,) [s]: the pinhole follows the hand."""
    if len(times):
        rec.stream.send_columns(
            CAMERA.rsplit("/", 1)[0],
            indexes=time_index(times),
            columns=pose_columns(T_world_camera),
        )


def log_camera(rec: Recording, time: float, image: RGBDImage) -> None:
    """One RGB-D frame at `time` [s]: colour (JPEG) and depth (uint16 [mm]) on the pinhole of its
    intrinsics (static: the same camera all run long)."""
    k = image.intrinsics
    pinhole = rr.Pinhole(
        focal_length=[k.fx, k.fy],
        principal_point=[k.cx, k.cy],
        width=k.width,
        height=k.height,
        camera_xyz=rr.ViewCoordinates.RDF,
        image_plane_distance=0.1,
    )
    rec.stream.log(CAMERA, pinhole, static=True)
    rec.stream.set_time("time", duration=time)
    rec.stream.log(f"{CAMERA}/rgb", rr.Image(image.rgb).compress(jpeg_quality=JPEG_QUALITY))
    depth = np.round(image.depth * DEPTH_UNITS).clip(0, np.iinfo(np.uint16).max)
    rec.stream.log(f"{CAMERA}/depth", rr.DepthImage(depth.astype(np.uint16), meter=DEPTH_UNITS))
    rec.stream.log(KEYPOINTS, rr.Clear(recursive=False))  # matches belong to their own frame


def log_keypoints(rec: Recording, time: float, image: RGBDImage, pixels: np.ndarray) -> None:
    """A frame a skill matched keypoints in, with the matched points (k, 2) [px] drawn on it."""
    log_camera(rec, time, image)
    rec.stream.log(KEYPOINTS, rr.Points2D(pixels, colors=[KEYPOINT_COLOR], radii=[2.0]))


def log_reference(rec: Recording, time: float, image: Path) -> None:
    """The product's reference view (the visual servo's target s*) from `time` [s] on."""
    if image.is_file():
        rec.stream.set_time("time", duration=time)
        rec.stream.log(REFERENCE, rr.EncodedImage(path=image))


def log_wrenches(rec: Recording, samples: list, t: np.ndarray, q: np.ndarray) -> None:
    """The pads' forces [N] as arrows from the pad frames' origins, 25 Hz, in the world frame.

    samples: (time [s], {finger: (force (3,) in its sensor frame, T_grasp_finger (4, 4))}).
    """
    if not samples:
        return
    times = np.array([s[0] for s in samples])
    keep = resample(times)
    for finger, color in FINGER_COLORS.items():
        origins, vectors = [], []
        for i in keep:
            T_world_grasp = rec.robot.T_world_grasp(arm_at(t, q, times[i]))
            force, T_grasp_finger = samples[i][1][finger]
            T_world_finger = T_world_grasp @ T_grasp_finger
            origins.append(T_world_finger[:3, 3])
            vectors.append(T_world_finger[:3, :3] @ force * FORCE_SCALE)
        _arrows(rec, f"{WRENCHES}/{finger}", times[keep], origins, vectors, color)
        rec.stream.set_time("time", duration=times[-1] + 1e-3)  # released: no arrows from here
        rec.stream.log(f"{WRENCHES}/{finger}", rr.Clear(recursive=False))


def _arrows(rec: Recording, path: str, times, origins, vectors, color) -> None:
    rec.stream.log(path, rr.Arrows3D.from_fields(colors=[color]), static=True)
    rec.stream.send_columns(
        path,
        indexes=time_index(times),
        columns=rr.Arrows3D.columns(origins=np.array(origins), vectors=np.array(vectors)),
    )


def half_resolution(image: RGBDImage) -> RGBDImage:
    """Every second pixel of an RGB-D frame, its intrinsics scaled to match (small on disk)."""
    k = image.intrinsics
    intrinsics = replace(
        k,
        fx=k.fx / 2,
        fy=k.fy / 2,
        cx=k.cx / 2,
        cy=k.cy / 2,
        width=image.rgb[::2, ::2].shape[1],
        height=image.rgb[::2, ::2].shape[0],
    )
    return replace(
        image,
        rgb=image.rgb[::2, ::2].copy(),
        depth=image.depth[::2, ::2].copy(),
        intrinsics=intrinsics,
    )
