"""Look at a placed product with the eye-in-hand camera and judge it (after release, after a push).

From where the hand is, a short "look" move takes the camera to a viewpoint that sees the whole
product standing at its target (skills.look_viewpoint): first the grasp frame shifted, its
orientation kept, until the optical axis passes through the product's centre, far enough for the
product, grown by LOOK_MARGIN, to fit in the image; else no move if the camera sees it from where
it is; else the camera turned to aim at it, from where it is or from the target's front, low to
straight above, whatever way the hand holds it. The camera pose is the measured joints through
the kinematic model; the verdict is runner.execution.placement_verdict's on the camera's
observation (runner.execution.placement_inspection). The hand then goes back where it was, so the
next stage starts from the same pose. Where no look move clears the shelf, the camera looks from
where it is.
"""

from __future__ import annotations

import numpy as np

from runner.api import FINGERS, StageContext
from runner.api.failures import (
    JUDGES,
    PLACE,
    Inspection,
    JobFailure,
    TargetArea,
    inspect,
    target_area,
    verdict,
)
from runner.api.motion import InterpolationError, JointMove, T_base_world, interpolated_move
from skills.look_viewpoint import sees_target, viewpoints

LOOK_SPEED = 0.1  # [m/s]
LOOK_MARGIN = 0.03  # the image holds the product's bounding sphere grown by this [m]
LOOK_SHORTER = (1.0, 0.8, 0.6)  # fractions of the look distance tried, farthest first
SETTLE = 0.2  # the arm comes to rest this long [s] before the frame is taken
INSPECTION_SEED = 0  # the RANSAC's seed


def checked_moves(
    ctx: StageContext, poses: list[np.ndarray], speed: float, opening: float = 0.0
) -> list[JointMove] | None:
    """Interpolated moves through `poses` from the commanded q, None when one cannot be solved or a
    sample of it puts the hand, its fingers `opening` [m] apart from the centre, into the shelf
    (the product itself is not in that world)."""
    q, moves = ctx.command.q, []
    for T in poses:
        try:
            move = interpolated_move(ctx.robot, q, T, speed, 0.5)
        except InterpolationError:
            return None
        if any(ctx.collides("placed", qk, opening) for qk in move.q):
            return None
        moves.append(move)
        q = move.q[-1]
    return moves


def T_base_camera(ctx: StageContext, q: np.ndarray) -> np.ndarray:
    """The camera's optical frame (4, 4) in the base frame at arm angles q [rad]."""
    return ctx.robot.frame_pose(ctx.robot.full_q(q), ctx.cell.robot.camera_frame)


def look_distance(area: TargetArea, ctx: StageContext) -> float:
    """Camera-to-centre distance [m] at which the grown bounding sphere fits in the image."""
    c = ctx.cell.camera
    half_angle = min(
        np.arctan2(min(c.cx, c.width - c.cx), c.fx), np.arctan2(min(c.cy, c.height - c.cy), c.fy)
    )
    return (float(np.linalg.norm(area.size)) / 2 + LOOK_MARGIN) / float(np.sin(half_angle))


def look_poses(ctx: StageContext, area: TargetArea) -> list[np.ndarray]:
    """Grasp poses (4, 4), base frame, from which the camera sees the product upright at its
    target (skills.look_viewpoint), in the order tried; the commanded pose among them where the
    camera sees it from there."""
    T_base_world_ = T_base_world(ctx.cell)
    T_base_camera_now = T_base_camera(ctx, ctx.command.q)
    T_world_camera = np.linalg.inv(T_base_world_) @ T_base_camera_now
    T_camera_grasp = np.linalg.inv(T_base_camera_now) @ ctx.T_base_grasp()
    boxes = [b for f in ctx.cell.fixtures for b in f.collision_boxes()]
    distances = [fraction * look_distance(area, ctx) for fraction in LOOK_SHORTER]
    return [
        T_base_world_ @ T @ T_camera_grasp
        for T in viewpoints(T_world_camera, area, distances)
        if sees_target(T, area, boxes, ctx.cell.camera)
    ]


def look(ctx: StageContext, area: TargetArea) -> list[JointMove]:
    """Stream the first look move that clears the shelf; returns it ([] when the camera sees the
    target from where it is, or when no move clears the shelf)."""
    T_now = ctx.T_base_grasp()
    for T in look_poses(ctx, area):
        if np.allclose(T, T_now, atol=1e-9):
            return []
        moves = checked_moves(ctx, [T], LOOK_SPEED, ctx.opening)
        if moves is not None:
            ctx.move(moves[0])
            return moves
    return []


def seen(ctx: StageContext, area: TargetArea, before):
    """The camera's observation of the product at `area` from the pose the arm settled at."""
    ctx.hold(SETTLE)
    T_base_camera_now = T_base_camera(ctx, ctx.joint_state().position)  # the measured joints
    T_world_camera = np.linalg.inv(T_base_world(ctx.cell)) @ T_base_camera_now
    boxes = [b for f in ctx.cell.fixtures for b in f.collision_boxes()]
    loads = tuple(ctx.finger_wrench(f).f_n for f in FINGERS)
    return inspect(ctx.rgbd(), T_world_camera, area, boxes, loads, INSPECTION_SEED, before)


def inspection(ctx: StageContext, kind: str) -> tuple[Inspection, JobFailure | None]:
    """Look at the product, judge what the camera sees (a PLACE or a PUSH), come back; recorded on
    ctx."""
    area = target_area(ctx.cell, ctx.job.place, ctx.product)
    placed = [i.camera for i in ctx.inspections if i.kind == PLACE and i.product == ctx.job.name]
    before = placed[-1] if kind != PLACE and placed else None
    T_back, moves = ctx.T_base_grasp(), look(ctx, area)
    observation = seen(ctx, area, before)
    if moves:
        ctx.move_to(T_back, LOOK_SPEED, 0.5)
    failure = JUDGES[kind](observation, area, ctx.time())
    record = Inspection(ctx.stage, kind, ctx.job.name, area, observation, verdict(failure))
    ctx.record_inspection(record)
    return record, failure
