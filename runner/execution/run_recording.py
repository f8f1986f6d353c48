"""The rerun recording of an executed run: cell, robot, products, planned and executed paths, camera
images, and the grasp signals of figure 4.21 (f_t, τ_n, f_nd, f_n, c̃, ω̂, modality) per job."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import rerun as rr

from runner.execution.execution_trace import GRASP_SIGNALS, ExecutionTrace
from runner.planning.cell_scene import product_size
from runner.planning.task_plan import GraspAttempt
from runner.recording import Recording, resample
from runner.robot import Robot

PLANNED_COLOR = (80, 200, 80, 255)
EXECUTED_COLOR = (220, 60, 60, 255)


def grasp_path(robot: Robot, q: np.ndarray) -> np.ndarray:
    """Grasp-frame positions (n, 3) [m] along arm configurations q (m, n)."""
    return np.array([robot.T_world_grasp(qi)[:3, 3] for qi in q]) if len(q) else np.zeros((0, 3))


class RunRecording:
    """Owns the Recording of one run; jobs are logged one after the other on the backend clock."""

    def __init__(self, path: Path, robot: Robot, boxes: list) -> None:
        self.robot = robot
        self.rec = Recording(path, robot, boxes)

    def log_plan(self, job: str, attempt: GraspAttempt | None) -> None:
        """The chosen plan's grasp-frame path, one line per request."""
        for request in attempt.requests if attempt else ():
            q = np.vstack([s.q for s in request.segments])
            self.rec.log_path(
                f"{job}/planned/{request.name}", grasp_path(self.robot, q[::5]), PLANNED_COLOR
            )

    def log_execution(
        self,
        job: str,
        trace: ExecutionTrace,
        opening: float,
        objects: list[tuple[float, str, np.ndarray, np.ndarray]],
    ) -> None:
        """Robot (measured joints, 25 Hz), executed grasp path, object poses, images, signals."""
        if not trace.t:
            return
        t = np.asarray(trace.t)
        q = np.asarray(trace.q_meas)
        idx = resample(t)
        self._log_robot_columns(
            t[idx], [self.robot.full_q(q[i], trace.pivot[i], opening) for i in idx]
        )
        self._log_joints(job, t[idx], np.asarray(trace.q_cmd)[idx], q[idx])
        self.rec.log_path(f"{job}/executed", grasp_path(self.robot, q[idx]), EXECUTED_COLOR)
        self._log_objects(objects)
        for time, rgb in trace.images:
            self.rec.stream.set_time("time", duration=time)
            self.rec.stream.log(f"camera/{job}", rr.Image(rgb))
        self._log_signals(job, trace)

    def _log_robot_columns(self, times: np.ndarray, configurations: list[np.ndarray]) -> None:
        """Every collision primitive's pose at every time, one send_columns per primitive."""
        model, data, geom = self.robot.augmented, self.robot.data, self.robot.collision_model
        geom_data = pin.GeometryData(geom)
        placements = []  # (n_times, n_geometries) of (translation (3,), quaternion xyzw (4,))
        for q in configurations:
            pin.forwardKinematics(model, data, q)
            pin.updateGeometryPlacements(model, data, geom, geom_data)
            placements.append(
                [
                    (m.translation.copy(), pin.Quaternion(m.rotation).coeffs().copy())
                    for m in geom_data.oMg
                ]
            )
        index = [rr.TimeColumn("time", duration=np.asarray(times, float))]
        for k, g in enumerate(geom.geometryObjects):
            translation = np.array([p[k][0] for p in placements])
            quaternion = np.array([p[k][1] for p in placements])
            self.rec.stream.send_columns(
                f"world/robot/{g.name}",
                indexes=index,
                columns=rr.Transform3D.columns(translation=translation, quaternion=quaternion),
            )

    def _log_objects(self, objects: list[tuple[float, str, np.ndarray, np.ndarray]]) -> None:
        """Each product's poses as one column (its box shape once), not one log call per sample."""
        by_name: dict[str, list[tuple[float, np.ndarray, np.ndarray]]] = {}
        for time, name, T, size in objects:
            by_name.setdefault(name, []).append((time, T, size))
        for name, samples in by_name.items():
            size = samples[0][2]
            self.rec.log_object(samples[0][0], name, samples[0][1], size)
            times = np.array([t for t, _, _ in samples])
            translation = np.array([T[:3, 3] for _, T, _ in samples])
            quaternion = np.array([pin.Quaternion(T[:3, :3]).coeffs() for _, T, _ in samples])
            self.rec.stream.send_columns(
                f"world/objects/{name}",
                indexes=[rr.TimeColumn("time", duration=times)],
                columns=rr.Transform3D.columns(translation=translation, quaternion=quaternion),
            )

    def _log_joints(
        self, job: str, times: np.ndarray, commanded: np.ndarray, measured: np.ndarray
    ) -> None:
        """Commanded and measured joint angles (figure 4.19's solid lines) [rad], (m, n) each."""
        index = [rr.TimeColumn("time", duration=times)]
        for kind, values in (("commanded", commanded), ("measured", measured)):
            for j in range(values.shape[1]):
                self.rec.stream.send_columns(
                    f"series/{job}/joints/{kind}/q{j + 1}",
                    indexes=index,
                    columns=rr.Scalars.columns(scalars=values[:, j]),
                )

    def _log_signals(self, job: str, trace: ExecutionTrace) -> None:
        """Figure 4.21's series as columns (one call per signal, not per sample)."""
        if not trace.grasp:
            return
        times = rr.TimeColumn("time", duration=np.asarray(trace.grasp_t))
        values = np.asarray(trace.grasp, float)  # (n, 7) in GRASP_SIGNALS order
        for k, name in enumerate(GRASP_SIGNALS):
            self.rec.stream.send_columns(
                f"series/{job}/{name}",
                indexes=[times],
                columns=rr.Scalars.columns(scalars=values[:, k]),
            )

    def close(self) -> None:
        """Flush the file."""
        self.rec.close()


def product_poses(backend, time: float) -> list[tuple[float, str, np.ndarray, np.ndarray]]:
    """(time, name, T_world_object, size) of every product a simulator scene holds (none for other backends)."""
    scene = getattr(backend, "scene", None)
    if scene is None:
        return []
    return [
        (time, name, p.T_world_object.copy(), product_size(p.config))
        for name, p in scene.products.items()
    ]
