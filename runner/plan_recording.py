"""The dry run's recording (plan.rrd): each job's chosen chain animated on the plan's clock, and
per request its planned paths — the grasp frame's trace and the held product's swept poses.

A job's planned requests follow one another (4.5); the product is in the fingers from the first
request that moves it held (R3, the lift, in the shipped chain).
Grasp candidates the planner rejected are logged as text at the job's start.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import rerun as rr

from runner.config import LoadedTask
from runner.config.pipeline_outline import outline_lines
from runner.planning.cell_scene import T_base_world, T_world_target, held_object, product_size
from runner.planning.task_plan import GraspAttempt, JobPlan, TaskPlan
from runner.recording import Recording, quat_xyzw, resample
from runner.recording_blueprint import CANDIDATES, MODALITY, PIVOT, STAGES
from runner.robot import PIVOT_FRAME

TRACE_COLOR = (80, 200, 80, 255)
SWEPT_COLOR = (60, 160, 220, 90)
SWEPT_EVERY = 5  # one swept pose of the held product per this many logged samples


@dataclass(frozen=True)
class PlannedRequest:
    """One request on the recording's clock: times (m,) [s], arm (m, n) [rad], pivot (m,) [rad],
    modality (m,), T_world_object (m, 4, 4) of the held product (empty when not held)."""

    name: str
    times: np.ndarray
    arm: np.ndarray
    pivot: np.ndarray
    modality: np.ndarray
    T_world_object: np.ndarray


def _request_samples(rec: Recording, request, t0: float, held, holding: bool) -> PlannedRequest:
    """The request's segments, resampled, starting at t0 [s]."""
    times, arm, pivot, modality, poses, t = [], [], [], [], [], t0
    for segment in request.segments:
        for i in resample(segment.t):
            times.append(t + segment.t[i])
            arm.append(segment.q[i])
            pivot.append(segment.pivot[i])
            modality.append(float(segment.modality))
            if holding:
                q = rec.robot.full_q(segment.q[i], segment.pivot[i], held.opening)
                poses.append(rec.robot.frame_pose(q, PIVOT_FRAME) @ held.T_grasp_object0)
        t += segment.duration
    arm_array = np.array(arm).reshape(len(times), rec.robot.n_arm)
    return PlannedRequest(
        request.name,
        np.array(times),
        arm_array,
        np.array(pivot),
        np.array(modality),
        np.array(poses).reshape(-1, 4, 4),
    )


def _log_request(rec: Recording, job: str, planned: PlannedRequest, opening: float) -> None:
    rec.log_robot(planned.times, planned.arm, np.full(len(planned.times), opening))
    points = np.array([rec.robot.T_world_grasp(q)[:3, 3] for q in planned.arm]).reshape(-1, 3)
    rec.log_path(f"{job}/{planned.name}/grasp_frame", points, TRACE_COLOR)
    if len(planned.T_world_object):
        rec.log_object_poses(job, planned.times, list(planned.T_world_object))


def _log_swept(rec: Recording, job: str, name: str, poses: np.ndarray, size: np.ndarray) -> None:
    """The held product's box at every SWEPT_EVERY-th pose of a request (static, translucent)."""
    poses = poses[::SWEPT_EVERY]
    centres = [T[:3, :3] @ [0, 0, size[2] / 2] + T[:3, 3] for T in poses]
    rec.stream.log(
        f"world/paths/{job}/{name}/swept",
        rr.Boxes3D(
            half_sizes=[size / 2] * len(poses),
            centers=centres,
            quaternions=[rr.Quaternion(xyzw=quat_xyzw(T[:3, :3])) for T in poses],
            colors=[SWEPT_COLOR],
            fill_mode="majorwireframe",
        ),
        static=True,
    )


def _log_rejected(rec: Recording, job: JobPlan, t0: float) -> None:
    for attempt in job.attempts:
        if not attempt.feasible:
            rec.log_text(t0, f"{CANDIDATES}/{job.job}", _rejection(attempt), level="WARN")


def _rejection(attempt: GraspAttempt) -> str:
    return f"grasp {attempt.grasp!r} rejected: {attempt.failed_request} {attempt.reason}: " + (
        attempt.message
    )


def _record_job(rec: Recording, loaded: LoadedTask, job: JobPlan, t0: float) -> float:
    """The chosen chain of one job from time t0 [s]; returns the end time."""
    product = loaded.products[job.product]
    spec = next(j for j in loaded.task.jobs if j.name == job.job)
    held = held_object(product, product.grasp(job.chosen_grasp))
    size = product_size(product)
    rec.log_object(t0, job.job, T_base_world(loaded.cell) @ spec.pick.matrix(), size)
    _log_rejected(rec, job, t0)
    t, holding, requests = t0, False, []
    for request in job.chosen.requests:
        holding = holding or request.holding
        planned = _request_samples(rec, request, t, held, holding)
        rec.log_text(t, STAGES, f"{job.job} {request.name} [{request.branch}]")
        _log_request(rec, job.job, planned, held.opening)
        if len(planned.T_world_object):
            _log_swept(rec, job.job, request.name, planned.T_world_object, size)
        requests.append(planned)
        t += sum(s.duration for s in request.segments)
    _log_plan_series(rec, requests)
    target = T_base_world(loaded.cell) @ T_world_target(loaded.cell, spec.place, product)
    rec.log_object(t, job.job, target, size)
    return t


def _log_plan_series(rec: Recording, requests: list[PlannedRequest]) -> None:
    times = np.concatenate([r.times for r in requests]) if requests else np.zeros(0)
    pivot = np.concatenate([r.pivot for r in requests]) if requests else np.zeros(0)
    modality = np.concatenate([r.modality for r in requests]) if requests else np.zeros(0)
    rec.log_series(f"{PIVOT}/planned", "pivot angle, planned [rad]", times, pivot)
    rec.log_series(f"{MODALITY}/planned", "modality (0 SA, 1 pivoting)", times, modality)


def record(rec: Recording, loaded: LoadedTask, plan: TaskPlan) -> None:
    """Log the cell and every planned job into rec, one job after the other."""
    home = np.asarray(loaded.cell.robot.home, float)[None, :]
    rec.log_robot(np.zeros(1), home, np.full(1, loaded.cell.gripper.max_width / 2))
    rec.log_text(0.0, STAGES, "\n".join(outline_lines(loaded.pipeline)))
    t = 0.0
    for job in plan.jobs:
        if job.feasible:
            t = _record_job(rec, loaded, job, t)
        else:
            _log_rejected(rec, job, t)
