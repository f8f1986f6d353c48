"""A rerun recording of the cell, the robot following its joint paths, and the held product."""

from __future__ import annotations

from pathlib import Path

import coal
import numpy as np
import pinocchio as pin
import rerun as rr

from runner.config.fixture import Box
from runner.robot import Robot

FIXTURE_COLOR = (150, 150, 160, 255)
ROBOT_COLOR = (240, 140, 40, 255)
OBJECT_COLOR = (60, 160, 220, 255)
SAMPLE_RATE = 25.0  # [Hz] of logged robot poses: smooth to the eye, small on disk


def _quat_xyzw(R: np.ndarray) -> list[float]:
    return pin.Quaternion(R).coeffs().tolist()


def _shape(geometry: coal.CollisionGeometry, color: tuple) -> rr.AsComponents | None:
    """A rerun archetype for a coal primitive, in the shape's own frame."""
    if isinstance(geometry, coal.Box):
        return rr.Boxes3D(half_sizes=[geometry.halfSide], colors=[color], fill_mode="solid")
    if isinstance(geometry, coal.Cylinder):
        return rr.Cylinders3D(
            lengths=[2 * geometry.halfLength], radii=[geometry.radius], colors=[color]
        )
    if isinstance(geometry, coal.Capsule):
        return rr.Capsules3D(
            lengths=[2 * geometry.halfLength],
            radii=[geometry.radius],
            translations=[[0, 0, -geometry.halfLength]],
            colors=[color],
        )
    if isinstance(geometry, coal.Sphere):
        return rr.Ellipsoids3D(
            half_sizes=[[geometry.radius] * 3], colors=[color], fill_mode="solid"
        )
    return None


def _transform(T: np.ndarray) -> rr.Transform3D:
    return rr.Transform3D(
        translation=T[:3, 3], quaternion=rr.Quaternion(xyzw=_quat_xyzw(T[:3, :3]))
    )


class Recording:
    """Owns one rerun FileSink `.rrd`; every log call goes to it alone."""

    def __init__(
        self, path: Path, robot: Robot, boxes: list[Box], application: str = "shelfbot"
    ) -> None:
        self.path = path
        self.robot = robot
        self.stream = rr.RecordingStream(application)
        self.stream.save(str(path))
        self._geometry_data = pin.GeometryData(robot.collision_model)
        self._log_cell(boxes)
        self._log_robot_shapes()

    def _log_cell(self, boxes: list[Box]) -> None:
        self.stream.log("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
        for box in boxes:
            self.stream.log(
                f"world/cell/{box.name}",
                rr.Boxes3D(
                    half_sizes=[box.size / 2],
                    centers=[box.T_world_box[:3, 3]],
                    quaternions=[rr.Quaternion(xyzw=_quat_xyzw(box.T_world_box[:3, :3]))],
                    colors=[FIXTURE_COLOR],
                    fill_mode="solid",
                ),
                static=True,
            )

    def _log_robot_shapes(self) -> None:
        for g in self.robot.collision_model.geometryObjects:
            shape = _shape(g.geometry, ROBOT_COLOR)
            if shape is not None:
                self.stream.log(f"world/robot/{g.name}", shape, static=True)

    def log_robot(self, time: float, q: np.ndarray) -> None:
        """Robot pose at `time` [s] for augmented configuration q (nq,)."""
        self.stream.set_time("time", duration=time)
        model = self.robot.augmented
        data = self.robot.data
        pin.forwardKinematics(model, data, q)
        pin.updateGeometryPlacements(model, data, self.robot.collision_model, self._geometry_data)
        for g, placement in zip(
            self.robot.collision_model.geometryObjects, self._geometry_data.oMg
        ):
            self.stream.log(f"world/robot/{g.name}", _transform(placement.homogeneous))

    def log_object(
        self, time: float, name: str, T_world_object: np.ndarray, size: np.ndarray
    ) -> None:
        """A box product's pose at `time` [s]; its frame is at the bottom-face centre."""
        self.stream.set_time("time", duration=time)
        self.stream.log(f"world/objects/{name}", _transform(T_world_object))
        self.stream.log(
            f"world/objects/{name}/shape",
            rr.Boxes3D(
                half_sizes=[size / 2],
                centers=[[0, 0, size[2] / 2]],
                colors=[OBJECT_COLOR],
                fill_mode="solid",
            ),
        )

    def log_scalar(self, time: float, path: str, value: float) -> None:
        """One sample of a time series (forces, c̃, ω̂, modality…)."""
        self.stream.set_time("time", duration=time)
        self.stream.log(f"series/{path}", rr.Scalars([value]))

    def log_path(self, name: str, points: np.ndarray, color: tuple = (80, 200, 80, 255)) -> None:
        """A static 3D polyline, e.g. the planned grasp-frame path. points (n, 3) [m]."""
        self.stream.log(
            f"world/paths/{name}", rr.LineStrips3D([points], colors=[color]), static=True
        )

    def close(self) -> None:
        """Flush and close the file."""
        self.stream.flush()
        self.stream.disconnect()


def resample(t: np.ndarray, rate: float = SAMPLE_RATE) -> np.ndarray:
    """Indices into the increasing times t (n,) [s] spaced about 1/rate apart, first and last kept."""
    if len(t) == 0:
        return np.zeros(0, int)
    grid = np.arange(t[0], t[-1], 1.0 / rate)
    idx = np.unique(np.searchsorted(t, grid).clip(0, len(t) - 1))
    return np.unique(np.append(idx, len(t) - 1))
