"""Where a released product rests, seen by the eye-in-hand RGB-D camera (and felt by the fingers).

The depth image is lifted into the world through the camera pose T_world_camera (measured
joints through the kinematic model) and the intrinsics; the points over the target's part of the
board, off every fixture, are the product's. A seeded RANSAC plane fit finds its largest visible
face; the product's known size and the target frame (which face looks where) turn that face into
a pose T_world_object: a near-vertical face is a side face (its normal gives the tilt, its
visible edges the position), a near-horizontal one the top of a standing product or a side of a
fallen one. Pads that still carry load mean the product never left the fingers.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from runner.api.observations import RGBDImage
from runner.config.fixture import Box
from runner.execution.placement_observation import (
    HELD,
    UNSEEN,
    PlacementObservation,
    TargetArea,
    box_corners_world,
    not_resting,
    observed,
)
from runner.execution.row_blocks import matmul_rows

STRIDE = 2  # every STRIDE-th pixel in each direction is lifted [px]
OFF_FIXTURE = 0.005  # points this close to a fixture box are the fixture's [m]
ABOVE_BOARD = 0.004  # points this close above the target's board are the board's [m]
MIN_POINTS = 150  # fewer product points than this: the camera does not see the product
RANSAC_ITERATIONS = 200
RANSAC_THRESHOLD = 0.004  # [m], four times the depth noise of the shipped camera
RANSAC_SAMPLE = 3000  # points the hypotheses are scored on
SCORE_ROWS = 512  # sample points per matrix product in the hypothesis scoring (see ransac_plane)
FAR_SLACK = 1e-6  # [m] a bound this much past a margin is past it despite any rounding
HELD_LOAD = 0.5  # a pad pressed this hard [N] after opening still holds the product
TOP_HEIGHT = 0.03  # a horizontal face this close to the product's height [m] is its top
CAMERA = "camera"


class Plane(NamedTuple):
    """A fitted plane: unit normal (3,) towards the camera, a point (3,) on it [m], the inlier mask
    (n,) of the points it was fitted to, their RMS distance [m]."""

    normal: np.ndarray
    point: np.ndarray
    inliers: np.ndarray
    residual: float


def lifted_points(image: RGBDImage, T_world_camera: np.ndarray, stride: int = STRIDE) -> np.ndarray:
    """World points (n, 3) [m] of the depth image's returns, every `stride`-th pixel."""
    k = image.intrinsics
    depth = image.depth[::stride, ::stride].astype(float)
    h, w = image.depth.shape
    v, u = np.mgrid[0:h:stride, 0:w:stride] + 0.5  # pixel centres [px]
    seen = np.isfinite(depth) & (depth > 0.0)
    z = depth[seen]
    p_camera = np.column_stack([(u[seen] - k.cx) / k.fx * z, (v[seen] - k.cy) / k.fy * z, z])
    return matmul_rows(p_camera, T_world_camera[:3, :3].T) + T_world_camera[:3, 3]


def reaches(box: Box, low: np.ndarray, high: np.ndarray, margin: float) -> bool:
    """Whether the box, grown by `margin` [m], may reach the axis-aligned world box low..high (3,)
    [m]: its world bounds overlap it (with FAR_SLACK more, which no rounding reaches)."""
    T = box.T_world_box
    half = np.abs(T[:3, :3]) @ (np.asarray(box.size) / 2) + margin + FAR_SLACK
    return bool(np.all(T[:3, 3] - half <= high) and np.all(T[:3, 3] + half >= low))


def row_norms(v: np.ndarray) -> np.ndarray:
    """Lengths (n,) of the rows of v (n, 3), summed as np.linalg.norm(v, axis=1) sums them,
    (x² + y²) + z², but by columns: 7x faster than numpy's reduction over rows of three."""
    squared = v * v
    return np.sqrt(squared[:, 0] + squared[:, 1] + squared[:, 2])


def bounds(points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Lowest and highest coordinates (3,) [m] of points (n, 3), column by column: numpy's axis-0
    reduction over three columns is 20x slower, and a minimum is the same in any order."""
    columns = np.ascontiguousarray(points.T)
    return columns.min(axis=1), columns.max(axis=1)


def off_fixtures(points: np.ndarray, boxes: list[Box], margin: float = OFF_FIXTURE) -> np.ndarray:
    """The points (n, 3) farther than `margin` [m] from every fixture box.

    A box whose grown bounds miss the points' bounds is farther than `margin` from all of them:
    skipped (most of a cell's boxes, each a pass over every point)."""
    keep = np.ones(len(points), bool)
    if len(points) == 0:
        return points
    low, high = bounds(points)
    for box in boxes:
        if not reaches(box, low, high, margin):
            continue
        T = box.T_world_box
        local = np.abs(matmul_rows(points - T[:3, 3], T[:3, :3])) - np.asarray(box.size) / 2
        keep &= row_norms(np.maximum(local, 0.0)) > margin
    return points[keep]


def over_target(points: np.ndarray, area: TargetArea) -> np.ndarray:
    """The points (n, 3) above the target's part of the board, up to the product's largest size,
    and in front of it by as much (where a product fallen forward lies)."""
    local, reach = area.local(points), float(area.size.max())
    inside = (
        (local[:, 0] >= area.x_back - 0.01)
        & (local[:, 0] <= area.x_front + reach)
        & (np.abs(local[:, 1]) <= area.half_width + 0.005)
        & (local[:, 2] >= ABOVE_BOARD)
        & (local[:, 2] <= reach + 0.03)
    )
    return points[inside]


def fitted_plane(points: np.ndarray) -> tuple[np.ndarray, np.ndarray, float]:
    """Least-squares plane of points (n, 3): unit normal, centroid [m], RMS distance [m]."""
    centroid = points.mean(axis=0)
    _, s, vt = np.linalg.svd(points - centroid, full_matrices=False)
    return vt[2], centroid, float(s[2] / np.sqrt(len(points)))


def ransac_plane(
    points: np.ndarray,
    p_world_camera: np.ndarray,
    rng: np.random.Generator,
    iterations: int = RANSAC_ITERATIONS,
    threshold: float = RANSAC_THRESHOLD,
) -> Plane:
    """The plane most points (n, 3) lie within `threshold` [m] of, refined on its inliers.

    Each hypothesis is the plane through 3 sample points drawn one after the other (one rng.choice
    each); all are scored at once, |s·n - a·n| <= threshold, whose rounding differs from
    |(s - a)·n|'s by ~1e-16 m, far below the 4 mm threshold."""
    sample = points[rng.choice(len(points), min(len(points), RANSAC_SAMPLE), replace=False)]
    triples = np.array([rng.choice(len(sample), 3, replace=False) for _ in range(iterations)])
    normals, anchors = _hypotheses(sample[triples])
    best = int(np.argmax(_plane_counts(sample, normals, anchors, threshold)))
    normal, a = normals[best], anchors[best]
    inliers = np.abs(matmul_rows(points - a, normal)) <= threshold
    normal, centroid, residual = fitted_plane(points[inliers])
    normal = normal if (p_world_camera - centroid) @ normal > 0.0 else -normal
    return Plane(normal, centroid, inliers, residual)


def _hypotheses(triples: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unit normals (k, 3) and first points (k, 3) [m] of the planes through point triples
    (k, 3, 3) that span one (degenerate triples are left out), each normal as one triple's
    np.cross and np.linalg.norm would form it."""
    a, b, c = triples[:, 0], triples[:, 1], triples[:, 2]
    normals = np.cross(b - a, c - a)
    norms = np.array([np.linalg.norm(n) for n in normals])  # each as the 1-D norm forms it
    spans = norms >= 1e-9
    return normals[spans] / norms[spans, None], a[spans]


def _plane_counts(
    sample: np.ndarray, normals: np.ndarray, anchors: np.ndarray, threshold: float
) -> np.ndarray:
    """Points of the sample (m, 3) within threshold [m] of each plane (normals, anchors (k, 3)):
    counts (k,). In row blocks: one large product goes multithreaded in BLAS and stalls when the
    machine's other cores are busy."""
    offsets = np.einsum("ki,ki->k", anchors, normals)
    counts = np.zeros(len(normals), dtype=int)
    for i in range(0, len(sample), SCORE_ROWS):
        distances = np.abs(sample[i : i + SCORE_ROWS] @ normals.T - offsets)
        counts += (distances <= threshold).sum(axis=0)
    return counts


def unit(v: np.ndarray) -> np.ndarray:
    """v (3,) scaled to length 1."""
    return v / np.linalg.norm(v)


def pose(x_axis: np.ndarray, z_axis: np.ndarray, origin: np.ndarray) -> np.ndarray:
    """T_world_object (4, 4) with the given x and (re-orthogonalised) z axes and origin [m]."""
    T = np.eye(4)
    z = unit(z_axis - (z_axis @ x_axis) * x_axis)
    T[:3, :3] = np.column_stack([x_axis, np.cross(z, x_axis), z])
    T[:3, 3] = origin
    return T


def extent(values: np.ndarray) -> tuple[float, float]:
    """Robust (low, high) of the values (n,): their 1st and 99th percentiles."""
    low, high = np.percentile(values, [1.0, 99.0])
    return float(low), float(high)


def side_face_pose(face: np.ndarray, plane: Plane, area: TargetArea) -> np.ndarray:
    """T_world_object (4, 4) of a product whose near-vertical face (points (n, 3) on it) is seen.

    Which face it is comes from the target frame (the horizontal box axis closest to its normal);
    its z axis is the face's direction closest to vertical; the origin is found from the face's
    horizontal middle and its bottom edge (or its middle when the whole face is seen)."""
    n, up = plane.normal, np.array([0.0, 0.0, 1.0])
    z = unit(up - (up @ n) * n)
    dots = area.T_world_target[:3, :2].T @ n
    k = int(np.argmax(np.abs(dots)))
    axis = np.sign(dots[k]) * n  # the object's x (k = 0) or y (k = 1) axis
    x = axis if k == 0 else np.cross(axis, z)
    across = np.cross(z, n)
    a_low, a_high = extent(matmul_rows(face, across))
    t_low, t_high = extent(matmul_rows(face, z))
    size = area.size
    height = t_low if t_high - t_low < size[2] - 0.01 else 0.5 * (t_low + t_high) - size[2] / 2
    on_face = (
        plane.point
        + (0.5 * (a_low + a_high) - plane.point @ across) * across
        + (height - plane.point @ z) * z
    )
    return on_board(pose(x, z, on_face - n * size[k] / 2), area)


def on_board(T_world_object: np.ndarray, area: TargetArea) -> np.ndarray:
    """The pose (4, 4) slid along its own z axis (within the seen face's plane) until its lowest
    corner touches the target's board: a face whose bottom edge is hidden still rests on it."""
    lowest = float(box_corners_world(T_world_object, area.size)[:, 2].min())
    T = T_world_object.copy()
    T[:3, 3] += (area.T_world_target[2, 3] - lowest) / T[2, 2] * T[:3, 2]
    return T


def lying_face_poses(face: np.ndarray, plane: Plane, area: TargetArea) -> list[np.ndarray]:
    """T_world_object (4, 4) of a product whose near-horizontal face is seen: the top of a standing
    product at its height, else a side face of a fallen one, z along either in-plane axis of the
    face's spread (the longer first: a face cut by the image's border may be the shorter)."""
    n, size = plane.normal, area.size
    height = float(plane.point[2] - area.T_world_target[2, 3])
    centre = np.array([np.mean(extent(face[:, i])) for i in range(3)])
    if abs(height - size[2]) <= TOP_HEIGHT:
        x_target = area.T_world_target[:3, 0]
        return [pose(unit(x_target - (x_target @ n) * n), n, centre - n * size[2])]
    _, _, vt = np.linalg.svd(face - face.mean(axis=0), full_matrices=False)
    return [fallen_pose(face, n, unit(axis - (axis @ n) * n), centre, area) for axis in vt[:2]]


def fallen_pose(
    face: np.ndarray, n: np.ndarray, z: np.ndarray, centre: np.ndarray, area: TargetArea
) -> np.ndarray:
    """T_world_object (4, 4) of a product fallen on the face (points (n, 3), normal n (3,), centre
    (3,) [m]) with its z axis along ±z (3,): the way away from the target (it fell about its
    bottom edge), the origin at the face's bottom end (in view when the top is not)."""
    z = z if (centre - area.T_world_target[:3, 3]) @ z > 0.0 else -z
    bottom = extent(matmul_rows(face, z))[0]
    return pose(n, z, centre + (bottom - centre @ z) * z - n * min(area.size[:2]) / 2)


def face_poses(face: np.ndarray, plane: Plane, area: TargetArea) -> list[np.ndarray]:
    """The T_world_object (4, 4) that could explain the seen face (points (n, 3) on `plane`)."""
    if abs(plane.normal[2]) < np.cos(np.pi / 4):
        return [side_face_pose(face, plane, area)]
    return lying_face_poses(face, plane, area)


def on_surface(
    points: np.ndarray,
    T_world_object: np.ndarray,
    size: np.ndarray,
    threshold: float = RANSAC_THRESHOLD,
) -> int:
    """How many points (n, 3) lie within `threshold` [m] of the box's surface at T_world_object."""
    local = matmul_rows(points - T_world_object[:3, 3], T_world_object[:3, :3]) - [
        0.0,
        0.0,
        size[2] / 2,
    ]
    q = np.abs(local) - size / 2
    largest = np.maximum(np.maximum(q[:, 0], q[:, 1]), q[:, 2])  # q.max(axis=1), by columns
    signed = row_norms(np.maximum(q, 0.0)) + np.minimum(largest, 0.0)
    return int(np.count_nonzero(np.abs(signed) <= threshold))


def segments_crossing(
    start: np.ndarray, ends: np.ndarray, T_world_box: np.ndarray, half: np.ndarray
) -> np.ndarray:
    """Which segments start (3,) → ends (n, 3) [m] cross the box of half sizes `half` (3,) [m]
    centred at T_world_box (4, 4) (slab test): (n,) bool."""
    R, centre = T_world_box[:3, :3], T_world_box[:3, 3]
    origin = (start - centre) @ R
    ray = matmul_rows(ends - centre, R) - origin  # (n, 3), the end at parameter 1
    with np.errstate(divide="ignore", invalid="ignore"):
        t1, t2 = (-half - origin) / ray, (half - origin) / ray
    low, high = np.minimum(t1, t2), np.maximum(t1, t2)
    # np.nanmax / np.nanmin over each row (fmax / fmin reductions), by columns
    t_in = np.fmax(np.fmax(low[:, 0], low[:, 1]), low[:, 2])
    t_out = np.fmin(np.fmin(high[:, 0], high[:, 1]), high[:, 2])
    return (t_in < t_out) & (t_out > 0.0) & (t_in < 1.0)


def seen_through(
    points: np.ndarray,
    p_world_camera: np.ndarray,
    T_world_object: np.ndarray,
    size: np.ndarray,
    margin: float = OFF_FIXTURE,
) -> int:
    """How many points (n, 3) the camera sees through the box at T_world_object (shrunk by `margin`
    [m]): their rays cross it before they end, so a product standing there would hide them."""
    T_world_box = T_world_object.copy()
    T_world_box[:3, 3] += T_world_object[:3, 2] * size[2] / 2
    return int(
        np.count_nonzero(segments_crossing(p_world_camera, points, T_world_box, size / 2 - margin))
    )


def estimated_pose(
    points: np.ndarray,
    scene: np.ndarray,
    p_world_camera: np.ndarray,
    area: TargetArea,
    rng: np.random.Generator,
) -> tuple[np.ndarray, Plane]:
    """T_world_object (4, 4) from the product's points (n, 3), and the face plane it was found from.

    The two largest planes each explain the product one way (a standing product's front, or the
    bottom of a fallen one); the pose that puts more of the points on the box's surface, less the
    points of the whole `scene` (m, 3) the camera sees through it, wins."""
    first = ransac_plane(points, p_world_camera, rng)
    candidates = [(T, first) for T in face_poses(points[first.inliers], first, area)]
    rest = points[~first.inliers]
    if len(rest) >= MIN_POINTS:
        second = ransac_plane(rest, p_world_camera, rng)
        candidates += [(T, second) for T in face_poses(rest[second.inliers], second, area)]
    return max(
        candidates,
        key=lambda c: (
            on_surface(points, c[0], area.size)
            - seen_through(scene, p_world_camera, c[0], area.size)
        ),
    )


def inspect(
    image: RGBDImage,
    T_world_camera: np.ndarray,
    area: TargetArea,
    boxes: list[Box],
    pad_loads: tuple[float, ...],
    seed: int = 0,
    before: PlacementObservation | None = None,
) -> PlacementObservation:
    """The camera's PlacementObservation of the product at `area` (pad_loads: fingers' f_n [N])."""
    if max(pad_loads, default=0.0) > HELD_LOAD:
        return not_resting(CAMERA, HELD)
    scene = lifted_points(image, T_world_camera)
    points = off_fixtures(over_target(scene, area), boxes)
    if len(points) < MIN_POINTS:
        return not_resting(CAMERA, UNSEEN)
    T_world_object, plane = estimated_pose(
        points, scene[::4], T_world_camera[:3, 3], area, np.random.default_rng(seed)
    )
    return observed(CAMERA, T_world_object, area, int(plane.inliers.sum()), plane.residual, before)
