"""A rerun recording of a cell: fixtures, the robot as its URDF tree, products, paths, series.

One `.rrd` file per run (runner.execution.run_recording) or dry run (runner.dry_run), with the
shipped layout (runner.recording_blueprint); optional extra sinks stream it live to a viewer
(runner.live_view). Time is the timeline `time` [s] on the backend clock (the plan's, dry).
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pinocchio as pin
import rerun as rr

from runner.config.fixture import Box
from runner.recording_blueprint import blueprint
from runner.robot import Robot
from runner.robot_tree import RobotTree

FIXTURE_COLOR = (150, 150, 160, 255)
OBJECT_COLOR = (60, 160, 220, 255)
SAMPLE_RATE = 25.0  # [Hz] of logged robot poses: smooth to the eye, small on disk
TIMELINE = "time"


def quat_xyzw(R: np.ndarray) -> list[float]:
    return pin.Quaternion(R).coeffs().tolist()


def _transform(T: np.ndarray) -> rr.Transform3D:
    return rr.Transform3D(translation=T[:3, 3], quaternion=rr.Quaternion(xyzw=quat_xyzw(T[:3, :3])))


def pose_columns(T: Sequence[np.ndarray]) -> rr.ComponentColumnList:
    """Transform3D columns of poses T (m × (4, 4)), e.g. T_world_object over time."""
    translation = np.array([Ti[:3, 3] for Ti in T]).reshape(-1, 3)
    quaternion = np.array([pin.Quaternion(Ti[:3, :3]).coeffs() for Ti in T]).reshape(-1, 4)
    return rr.Transform3D.columns(translation=translation, quaternion=quaternion)


def time_index(times: np.ndarray) -> list[rr.TimeColumn]:
    """The `time` index of a send_columns call, times (m,) [s]."""
    return [rr.TimeColumn(TIMELINE, duration=np.asarray(times, float))]


class Recording:
    """Owns one rerun stream: the `.rrd` file at path, and any live sinks beside it."""

    def __init__(
        self,
        path: Path,
        robot: Robot,
        boxes: list[Box],
        *,
        executed: bool = True,
        sinks: Sequence[rr.GrpcSink] = (),
        application: str = "shelfbot",
    ) -> None:
        self.path = path
        self.robot = robot
        self.stream = rr.RecordingStream(application)
        self.stream.set_sinks(rr.FileSink(str(path)), *sinks)
        self._log_cell(boxes)
        self.tree = RobotTree(self.stream, robot)
        self.stream.send_blueprint(blueprint(executed, self.tree.entity))

    def _log_cell(self, boxes: list[Box]) -> None:
        self.stream.log("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
        for box in boxes:
            self.stream.log(
                f"world/cell/{box.name}",
                rr.Boxes3D(
                    half_sizes=[box.size / 2],
                    centers=[box.T_world_box[:3, 3]],
                    quaternions=[rr.Quaternion(xyzw=quat_xyzw(box.T_world_box[:3, :3]))],
                    colors=[FIXTURE_COLOR],
                    fill_mode="solid",
                ),
                static=True,
            )

    def log_robot(self, times: np.ndarray, arm: np.ndarray, opening: np.ndarray) -> None:
        """The robot at times (m,) [s]: arm angles (m, n) [rad], finger opening (m,) [m]."""
        self.tree.animate(times, arm, opening)

    def log_object(
        self, time: float, name: str, T_world_object: np.ndarray, size: np.ndarray
    ) -> None:
        """A box product's pose at `time` [s]; its frame is at the bottom-face centre."""
        self.stream.set_time(TIMELINE, duration=time)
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

    def log_object_poses(self, name: str, times: np.ndarray, T: Sequence[np.ndarray]) -> None:
        """A product's poses T_world_object (m × (4, 4)) at times (m,) [s], as one column."""
        if len(times):
            self.stream.send_columns(
                f"world/objects/{name}", indexes=time_index(times), columns=pose_columns(T)
            )

    def log_series(self, path: str, label: str, times: np.ndarray, values: np.ndarray) -> None:
        """A named time series at entity path: values (m,) at times (m,) [s]; label has the unit."""
        self.stream.log(path, rr.SeriesLines(names=[label]), static=True)
        if len(times):
            self.stream.send_columns(
                path,
                indexes=time_index(times),
                columns=rr.Scalars.columns(scalars=np.asarray(values, float)),
            )

    def log_text(self, time: float, path: str, text: str, level: str = "INFO") -> None:
        """One line of a text log at `time` [s] (stage spans, rejected candidates)."""
        self.stream.set_time(TIMELINE, duration=time)
        self.stream.log(path, rr.TextLog(text, level=level))

    def log_path(self, name: str, points: np.ndarray, color: tuple = (80, 200, 80, 255)) -> None:
        """A static 3D polyline, e.g. the planned grasp-frame path. points (n, 3) [m]."""
        self.stream.log(
            f"world/paths/{name}", rr.LineStrips3D([points], colors=[color]), static=True
        )

    def close(self) -> None:
        """Flush and close the file (and the live sinks)."""
        self.stream.flush()
        self.stream.disconnect()


def resample(t: np.ndarray, rate: float = SAMPLE_RATE) -> np.ndarray:
    """Indices into the increasing times t (n,) [s] spaced about 1/rate apart, first and last kept."""
    if len(t) == 0:
        return np.zeros(0, int)
    grid = np.arange(t[0], t[-1], 1.0 / rate)
    idx = np.unique(np.searchsorted(t, grid).clip(0, len(t) - 1))
    return np.unique(np.append(idx, len(t) - 1))
