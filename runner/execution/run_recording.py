"""The rerun recording of an executed run: cell, the robot's URDF tree on the measured joints,
products, planned and executed paths, the camera and the pads' forces, stage spans, and the
signals of figures 3.7 and 4.21 as named series with units; and beside it the series file the
run's figures are drawn from (runner.execution.run_series, `shelfbot report`)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pinocchio as pin
import rerun as rr

from runner.config.object import ObjectConfig
from runner.execution.execution_trace import ExecutionTrace
from runner.execution.run_series import SERIES_FILE, JobSeries, write_series
from runner.execution.sensor_recording import (
    log_camera,
    log_camera_poses,
    log_keypoints,
    log_reference,
    log_wrenches,
)
from runner.planning.cell_scene import product_size
from runner.planning.task_plan import JobPlan
from runner.recording import Recording, resample
from runner.recording_blueprint import CANDIDATES, FORCE, JOINTS, MODALITY, PIVOT, SLIP, STAGES
from runner.robot import Robot

PLANNED_COLOR = (80, 200, 80, 255)
EXECUTED_COLOR = (220, 60, 60, 255)
SIGNALS = (  # GraspSample field, entity path, label with its unit
    ("f_n", f"{FORCE}/f_n", "f_n grasp force, commanded [N]"),
    ("f_nd", f"{FORCE}/f_nd", "f_nd dynamic part |C_d ω̂| (3.51) [N]"),
    ("f_t", f"{FORCE}/f_t", "f_t tangential friction (B.6) [N]"),
    ("tau_n", f"{SLIP}/tau_n", "τ_n torsional friction (B.7) [N m]"),
    ("omega_hat", f"{SLIP}/omega_hat", "ω̂ observed slip rate (3.32) [rad/s]"),
    ("c_tilde", f"{SLIP}/c_tilde", "c̃ normalised CoR (2.80) [-]"),
    ("modality", f"{MODALITY}/executed", "modality (0 SA, 1 pivoting)"),
)
STATIC_FORCES = (  # modality, entity path, label: f_n − f_nd where that modality runs
    (0, f"{FORCE}/f_nLS", "k_s f_nLS static part, slipping avoidance (3.50) [N]"),
    (1, f"{FORCE}/f_nP", "f_nP pivoting force (3.54) [N]"),
)


def grasp_path(robot: Robot, q: np.ndarray) -> np.ndarray:
    """Grasp-frame positions (n, 3) [m] along arm configurations q (m, n)."""
    return np.array([robot.T_world_grasp(qi)[:3, 3] for qi in q]) if len(q) else np.zeros((0, 3))


def arm_frame_poses(robot: Robot, q: np.ndarray, frames: Sequence[str]) -> list[list[np.ndarray]]:
    """Per frame, T_world_frame (4, 4) at each arm configuration of q (m, n): what
    robot.frame_pose(robot.full_q(q_i), frame) gives, from one forward kinematics per q_i."""
    model, data = robot.augmented, robot.data
    ids = [model.getFrameId(frame) for frame in frames]
    poses: list[list[np.ndarray]] = [[] for _ in frames]
    for qi in q:
        pin.framesForwardKinematics(model, data, robot.full_q(qi))
        for frame_id, kept in zip(ids, poses):
            kept.append(data.oMf[frame_id].homogeneous.copy())
    return poses


class RunRecording:
    """Owns the Recording of one run; jobs are logged one after the other on the backend clock."""

    def __init__(
        self, path: Path, robot: Robot, boxes: list, sinks: Sequence[rr.GrpcSink] = ()
    ) -> None:
        self.robot = robot
        self.rec = Recording(path, robot, boxes, sinks=sinks)
        self.series: dict[str, JobSeries] = {}

    def log_plan(self, job: JobPlan, time: float, product: ObjectConfig) -> None:
        """The chosen plan's grasp-frame path per request, the rejected grasps, the reference view."""
        for attempt in job.attempts:
            if not attempt.feasible:
                text = f"{job.job}: grasp {attempt.grasp!r} rejected at {attempt.failed_request}"
                self.rec.log_text(time, CANDIDATES, f"{text} ({attempt.reason}): {attempt.message}")
        if job.chosen is None:
            return
        for request in job.chosen.requests:
            q = np.vstack([s.q for s in request.segments])
            self.rec.log_path(
                f"{job.job}/planned/{request.name}", grasp_path(self.robot, q[::5]), PLANNED_COLOR
            )
        log_reference(self.rec, time, Path(product.grasp(job.chosen_grasp).pregrasp.image))

    def log_execution(
        self,
        job: str,
        trace: ExecutionTrace,
        opening: float,
        objects: list[tuple[float, str, np.ndarray, np.ndarray]],
    ) -> None:
        """Robot (measured joints, 25 Hz), paths, products, camera, pads, stages, signals."""
        self.series[job] = JobSeries.from_trace(trace)
        if not trace.t:
            return
        t, q = np.asarray(trace.t), np.asarray(trace.q_meas)
        idx = resample(t)
        self.rec.log_robot(t[idx], q[idx], trace.finger_position(t[idx], opening))
        self._log_joints(t[idx], np.asarray(trace.q_cmd)[idx], q[idx])
        grasps, cameras = arm_frame_poses(
            self.robot, q[idx], (self.robot.grasp_frame, self.robot.spec.camera_frame)
        )
        executed = np.array([T[:3, 3] for T in grasps]) if len(grasps) else np.zeros((0, 3))
        self.rec.log_path(f"{job}/executed", executed, EXECUTED_COLOR)
        self._log_objects(objects)
        log_camera_poses(self.rec, t[idx], cameras)
        for time, image in trace.images:
            log_camera(self.rec, time, image)
        for time, image, pixels in trace.keypoints:
            log_keypoints(self.rec, time, image, pixels)
        log_wrenches(self.rec, trace.wrenches, t, q)
        self._log_stages(job, trace)
        self._log_signals(self.series[job])

    def _log_objects(self, objects: list[tuple[float, str, np.ndarray, np.ndarray]]) -> None:
        """Each product's poses as one column (its box shape once), not one log call per sample."""
        by_name: dict[str, list[tuple[float, np.ndarray, np.ndarray]]] = {}
        for time, name, T, size in objects:
            by_name.setdefault(name, []).append((time, T, size))
        for name, samples in by_name.items():
            self.rec.log_object(samples[0][0], name, samples[0][1], samples[0][2])
            times = np.array([t for t, _, _ in samples])
            self.rec.log_object_poses(name, times, [T for _, T, _ in samples])

    def _log_joints(self, times: np.ndarray, commanded: np.ndarray, measured: np.ndarray) -> None:
        """Commanded and measured joint angles (figure 4.19's solid lines) [rad], (m, n) each."""
        for kind, values in (("commanded", commanded), ("measured", measured)):
            for j in range(values.shape[1]):
                label = f"q{j + 1} {kind} [rad]"
                self.rec.log_series(f"{JOINTS}/{kind}/q{j + 1}", label, times, values[:, j])

    def _log_stages(self, job: str, trace: ExecutionTrace) -> None:
        """Each stage's span: the state timeline's lane and a text line at its start and end."""
        for span in trace.stages:
            self.rec.log_text(span.start, STAGES, f"{job}: {span.name} ({span.skill}) started")
            self.rec.stream.log(STAGES, rr.StateChange(state=[f"{job}: {span.name}"]))
            if np.isfinite(span.end):
                level = "INFO" if span.status == "done" else "WARN"
                self.rec.log_text(span.end, STAGES, f"{job}: {span.name} {span.status}", level)
        end = trace.t[-1]
        self.rec.stream.set_time("time", duration=end)
        self.rec.stream.log(STAGES, rr.StateChange(state=[""]))

    def _log_signals(self, series: JobSeries) -> None:
        """Figures 3.7 and 4.21's series as columns (one call per signal, not per sample)."""
        t = series.grasp_t
        for field, path, label in SIGNALS:
            self.rec.log_series(path, label, t, getattr(series, field))
        for modality, path, label in STATIC_FORCES:
            self.rec.log_series(path, label, t, series.static_force(modality))
        measured = "pivot angle, measured ∫ω̂ dt (3.32) [rad]"
        self.rec.log_series(f"{PIVOT}/measured", measured, t, series.pivot_measured())
        idx = resample(series.arm_t)
        arm_t = series.arm_t[idx]
        planned = series.pivot_held()[idx]
        self.rec.log_series(f"{PIVOT}/planned", "pivot angle, planned [rad]", arm_t, planned)
        speed = series.pivot_speed()[idx]
        self.rec.log_series(f"{PIVOT}/speed", "virtual joint speed, planned [rad/s]", arm_t, speed)

    def close(self) -> None:
        """Flush the recording; write the series file beside it."""
        self.rec.close()
        write_series(self.rec.path.parent / SERIES_FILE, self.series)


def product_poses(backend, time: float) -> list[tuple[float, str, np.ndarray, np.ndarray]]:
    """(time, name, T_world_object, size) of every product a simulator scene holds (none for other backends)."""
    scene = getattr(backend, "scene", None)
    if scene is None:
        return []
    return [
        (time, name, p.T_world_object.copy(), product_size(p.config))
        for name, p in scene.products.items()
    ]
