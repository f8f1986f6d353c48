"""The target of the servo: the RGB-D view stored at a pre-grasp pose, and where it was taken."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from runner.api import Intrinsics
from runner.api.images import depth_path_for, read_depth
from runner.api.robot_model import Robot
from skills.servo.exceptions import ReferenceViewError


@dataclass(frozen=True, eq=False)
class ReferenceView:
    """rgb uint8 (h, w, 3), depth [m] float32 (h, w), intrinsics, and T_object_camera (4, 4):
    the camera optical frame at the pre-grasp, in the object frame (T_object_pregrasp · T_grasp_camera)."""

    rgb: np.ndarray
    depth: np.ndarray
    intrinsics: Intrinsics
    T_object_camera: np.ndarray

    @staticmethod
    def load(pregrasp, intrinsics: Intrinsics, T_grasp_camera: np.ndarray) -> ReferenceView:
        """From a product's PreGrasp (runner.config.object): its image, its depth file, its pose."""
        depth_path = pregrasp.depth or depth_path_for(Path(pregrasp.image))
        rgb = cv2.imread(str(pregrasp.image), cv2.IMREAD_COLOR)
        if rgb is None:
            raise ReferenceViewError(
                Path(pregrasp.image),
                "cannot read the reference image (run `shelfbot objects capture`)",
            )
        if not Path(depth_path).is_file():
            raise ReferenceViewError(
                Path(depth_path), "no reference depth (run `shelfbot objects capture`)"
            )
        depth = read_depth(Path(depth_path))
        if depth.shape != rgb.shape[:2] or (intrinsics.height, intrinsics.width) != depth.shape:
            raise ReferenceViewError(
                Path(depth_path),
                f"image {rgb.shape[:2]} and depth {depth.shape} "
                f"do not match the camera {intrinsics.height}x{intrinsics.width}",
            )
        return ReferenceView(
            cv2.cvtColor(rgb, cv2.COLOR_BGR2RGB),
            depth,
            intrinsics,
            pregrasp.pose.matrix() @ T_grasp_camera,
        )


def T_grasp_camera(robot: Robot, grasp_frame: str, camera_frame: str) -> np.ndarray:
    """Camera optical frame in the grasp frame (4, 4), fixed by the URDF."""
    q = robot.full_q(np.zeros(len(robot.index.arm)))
    return np.linalg.solve(robot.frame_pose(q, grasp_frame), robot.frame_pose(q, camera_frame))
