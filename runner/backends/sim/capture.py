"""`shelfbot objects capture NAME`: the pre-grasp reference views of a product, rendered on the simulator.

The thesis acquires s* "offline by bringing by hand the robot in the desired pregrasp pose"
(4.3.1); here the product stands on the cell's tray at a nominal pose (label towards the
robot) or lies there in a given orientation (a knocked-over or upside-down product, 4.4.3-4.4.4,
whose view has the tray under a different face), the arm goes by IK to each pre-grasp pose, and
the eye-in-hand camera's RGB-D frame is stored: `<image>` (8-bit RGB PNG) and `<image stem>.depth.png` (16-bit PNG, DEPTH_UNIT per
count, 0 = no return), at the paths the product YAML names (`pregrasp.image`, `pregrasp.depth`).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np
from pydantic import ValidationError

from runner.api import ShelfbotError
from runner.api.config import ConfigError, ObjectConfig, Pose, read_yaml
from runner.api.images import DEPTH_UNIT, depth_counts, depth_path_for, store_png
from runner.api.planning import ik_solutions
from runner.api.robot_model import Robot, rot_z
from runner.backends.sim.object_truth import box_corners, box_size
from runner.backends.sim.sim_backend import SimBackend

SETTLE_TOLERANCE = 1e-6  # [rad] joint error at which the arm has reached the pre-grasp
SETTLE_TIMEOUT = 10.0  # [s] of simulated time the arm may take to get there
TRAY_MARGIN = 0.01  # [m] between the product's front edge and the tray's edge
FRAMES = 16  # frames averaged per view: the stored s* carries less sensor noise than one frame


class CaptureError(ShelfbotError):
    """A reference view could not be captured; names the product and grasp."""

    def __init__(self, product: str, grasp: str, message: str) -> None:
        super().__init__(f"capture {product}/{grasp}: {message}")
        self.product, self.grasp = product, grasp


class UnknownProductError(ShelfbotError):
    """No product file of that name in the library; lists the names there are."""

    def __init__(self, name: str, valid: list[str]) -> None:
        super().__init__(
            f"no product {name!r} in the library; products: {', '.join(sorted(valid)) or '(none)'}"
        )
        self.name, self.valid = name, sorted(valid)


class UnknownJobError(ShelfbotError):
    """No job of that name in the task; lists the names there are."""

    def __init__(self, name: str, valid: list[str]) -> None:
        super().__init__(f"no job {name!r} in the task; jobs: {', '.join(valid) or '(none)'}")
        self.name, self.valid = name, valid


@dataclass(frozen=True, eq=False)
class CapturedView:
    """One stored view: grasp name, its files, camera pose T_world_camera (4, 4), arm q (n,) [rad],
    and those of its files the capture wrote (the others held the view already)."""

    grasp: str
    image: Path
    depth: Path
    T_world_camera: np.ndarray
    q: np.ndarray
    written: tuple[Path, ...] = ()


def product_file(library: Path, name: str) -> Path:
    """The `kind: object` YAML under `library` (a folder, searched recursively) whose `name:` is `name`.

    Read without validation: a new product is invalid until its reference views exist.
    """
    found: dict[str, Path] = {}
    for path in sorted(Path(library).rglob("*.y*ml")):
        try:
            data = read_yaml(path).data
        except ConfigError:  # a broken file is `shelfbot validate`'s to report, not a product
            continue
        if (
            isinstance(data, dict)
            and data.get("kind") == "object"
            and isinstance(data.get("name"), str)
        ):
            found.setdefault(data["name"], path)
    if name not in found:
        raise UnknownProductError(name, list(found))
    return found[name]


def load_for_capture(path: Path) -> ObjectConfig:
    """The product YAML, validated except for the reference files capture is about to write.

    Texture and image paths are resolved against the YAML's folder by hand, since the loader's
    file check would reject the (not yet existing) reference images.
    """
    data = read_yaml(path).data
    base = path.resolve().parent
    textures = data.get("sim", {}).get("textures", {})
    data["sim"]["textures"] = {face: str(base / ref) for face, ref in textures.items()}
    for grasp in data.get("grasps", []):
        pregrasp = grasp.get("pregrasp", {})
        image = base / pregrasp.get("image", "")
        pregrasp["image"] = str(image)
        pregrasp["depth"] = (
            str(base / pregrasp["depth"]) if "depth" in pregrasp else str(depth_path_for(image))
        )
    return ObjectConfig.model_validate(data)


def resting_on_tray(
    cell, product: ObjectConfig, R_world_object: np.ndarray, xy: np.ndarray
) -> np.ndarray:
    """T_world_object (4, 4) with orientation R_world_object (3, 3), its lowest corner on the tray at xy (2,)."""
    T = np.eye(4)
    T[:3, :3] = R_world_object
    lowest = float((box_corners(box_size(product.geometry)) @ R_world_object.T)[:, 2].min())
    T[:2, 3] = xy
    T[2, 3] = _tray(cell).T_world_top()[2, 3] - lowest
    return T


def _tray(cell):
    trays = [f for f in cell.fixtures if getattr(f, "type", "") == "tray"]
    if not trays:
        raise ShelfbotError(f"cell {cell.name!r} has no tray to capture products on")
    return trays[0]


def tray_poses(
    cell, product: ObjectConfig, count: int = 5, R_world_object: np.ndarray | None = None
) -> list[np.ndarray]:
    """Candidate T_world_object (4, 4) on the cell's tray, nearest first: front face towards the robot,
    or in orientation R_world_object (3, 3) resting on its lowest face.

    Several, from the tray's near edge to its far edge: the top pre-grasps of tall products
    are out of reach over the far half and the front pre-grasps too close over the near one.
    The reference view is the camera relative to the object, so where it was taken is free.
    """
    tray = _tray(cell)
    T_world_top = tray.T_world_top()
    to_base = np.linalg.solve(T_world_top, np.append(cell.robot.base.matrix()[:3, 3], 1.0))[:2]
    axis = int(np.argmax(np.abs(to_base)))
    facing_robot = rot_z(float(np.arctan2(to_base[1], to_base[0])))
    R = (
        (T_world_top @ facing_robot)[:3, :3]
        if R_world_object is None
        else np.asarray(R_world_object, float)
    )
    R_top_object = T_world_top[:3, :3].T @ R
    half = (
        float(np.abs(R_top_object[axis]) @ box_size(product.geometry)) / 2
    )  # extent along the tray axis
    room = max(tray.size[axis] / 2 - half - TRAY_MARGIN, 0.0)
    poses = []
    for offset in np.linspace(room, -room, count) * np.sign(to_base[axis]):
        p_top = np.zeros(4)
        p_top[axis], p_top[3] = offset, 1.0
        poses.append(resting_on_tray(cell, product, R, (T_world_top @ p_top)[:2]))
    return poses


def pregrasp_configuration(
    robot: Robot, cell, grasp, T_world_object: np.ndarray, rng: np.random.Generator
) -> np.ndarray | None:
    """Arm angles (n,) [rad] putting the grasp frame at the grasp's pre-grasp, or None when out of reach."""
    T_base_pregrasp = np.linalg.solve(
        cell.robot.base.matrix(), T_world_object @ grasp.pregrasp.pose.matrix()
    )
    template = robot.full_q(np.asarray(cell.robot.home))
    solutions = ik_solutions(
        robot, cell.robot.grasp_frame, T_base_pregrasp, template, robot.index.arm, rng
    )
    return solutions[0][robot.index.arm] if solutions else None


def reach(backend: SimBackend, q: np.ndarray) -> None:
    """Stream q (n,) [rad] and let the arm settle on it."""
    backend.command_joint_positions(q)
    deadline = backend.time() + SETTLE_TIMEOUT
    while (
        backend.time() < deadline
        and np.max(np.abs(backend.joint_state().position - q)) > SETTLE_TOLERANCE
    ):
        backend.advance(0.1)


def averaged_frame(
    backend: SimBackend, frames: int, period: float
) -> tuple[np.ndarray, np.ndarray]:
    """Mean RGB uint8 (h, w, 3) and mean depth [m] (h, w) of `frames` consecutive frames."""
    rgb, depth, seen = None, None, None
    for _ in range(frames):
        backend.advance(period)
        image = backend.rgbd()
        valid = image.depth > 0
        rgb = image.rgb.astype(float) if rgb is None else rgb + image.rgb
        depth = (
            np.where(valid, image.depth, 0.0)
            if depth is None
            else depth + np.where(valid, image.depth, 0.0)
        )
        seen = valid.astype(int) if seen is None else seen + valid
    mean_depth = np.where(
        seen == frames, depth / np.maximum(seen, 1), 0.0
    )  # edge pixels: no return
    return np.clip(np.round(rgb / frames), 0, 255).astype(np.uint8), mean_depth


def denoised_depth(depth: np.ndarray) -> np.ndarray:
    """5x5 median of a depth image [m] (h, w): flattens the residual noise on faces, keeps their edges.

    Medians keep planes planar to well under DEPTH_UNIT at these slopes, and the residual
    noise would otherwise make the 16-bit PNG incompressible.
    """
    return cv2.medianBlur(depth_counts(depth), 5).astype(np.float32) * DEPTH_UNIT


def capture_view(
    robot: Robot,
    cell,
    product: ObjectConfig,
    grasp,
    rng: np.random.Generator,
    seed: int = 0,
    poses: list[np.ndarray] | None = None,
) -> CapturedView:
    """Bring the arm to the grasp's pre-grasp by IK, put the product on the tray, render, write the files.

    poses: candidate T_world_object (4, 4) of the product, the first reachable one used (default:
    tray_poses, standing). A fresh simulator per view, and the product put down once the arm is
    there: passing through it on the way, the open fingers could close around it and pick it.
    """
    for T_world_object in tray_poses(cell, product) if poses is None else poses:
        q = pregrasp_configuration(robot, cell, grasp, T_world_object, rng)
        if q is not None:
            break
    else:
        raise CaptureError(
            product.name,
            grasp.name,
            "the pre-grasp pose is out of the arm's reach everywhere on the tray",
        )
    # Awake throughout: a reference view must not move with the sleep rule (a product asleep a
    # few steps early rests microns elsewhere, enough to change depth counts), and a capture is
    # a few frames of one product, where sleeping saves nothing.
    backend = SimBackend.from_cell(cell, seed=seed, sleep_tolerance=None)
    reach(backend, q)
    backend.add_product(product.name, product, T_world_object)
    rgb, depth = averaged_frame(backend, FRAMES, 1.0 / cell.camera.rate)
    if backend.events():  # checked before writing: a disturbed view must not replace a good one
        raise CaptureError(
            product.name, grasp.name, f"the scene changed while capturing: {backend.events()}"
        )
    image, depth_file = Path(grasp.pregrasp.image), Path(grasp.pregrasp.depth)
    pixels = {
        image: cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR),
        depth_file: depth_counts(denoised_depth(depth)),
    }
    try:
        written = tuple(path for path, values in pixels.items() if store_png(path, values))
    except OSError as exc:
        raise CaptureError(product.name, grasp.name, str(exc)) from None
    T_world_camera = backend.sim.arm.T_world_frame(cell.robot.camera_frame)
    q = backend.joint_state().position
    return CapturedView(grasp.name, image, depth_file, T_world_camera, q, written)


def capture_product(
    cell,
    product_yaml: Path,
    seed: int = 0,
    T_world_object: np.ndarray | None = None,
    grasps: list[str] | None = None,
) -> list[CapturedView]:
    """Render and write the reference views of the grasps of the product in `product_yaml`.

    cell: a validated runner.config.cell.CellConfig. T_world_object (4, 4): the product lying there
    (e.g. a job's pick pose; its orientation kept elsewhere on the tray when that pre-grasp is out
    of reach), else standing label-out. grasps: only these (default: all). Returns the views in the
    order of the grasps.
    """
    product = load_for_capture(Path(product_yaml))
    chosen = [g for g in product.grasps if grasps is None or g.name in grasps]
    unknown = sorted(set(grasps or []) - {g.name for g in product.grasps})
    if unknown:
        raise CaptureError(
            product.name,
            unknown[0],
            f"no such grasp; grasps: {', '.join(g.name for g in product.grasps)}",
        )
    poses = None
    if T_world_object is not None:
        T = np.asarray(T_world_object, float)
        on_tray = tray_poses(cell, product, R_world_object=T[:3, :3])
        poses = (
            on_tray if np.allclose(T[:3, 3], 0.0) else [T, *on_tray]
        )  # an orientation only: on the tray
    robot = Robot.from_cell(cell)
    rng = np.random.default_rng(seed)
    return [capture_view(robot, cell, product, g, rng, seed, poses) for g in chosen]


def job_pick_pose(task_yaml: Path, job_name: str) -> np.ndarray:
    """T_world_object (4, 4) of a job's `pick` in a task YAML, read without validating the task (its
    products may lack the very views being captured); names the jobs there are."""
    data = read_yaml(Path(task_yaml)).data
    jobs = data.get("jobs", []) if isinstance(data, dict) else []
    for job in (j for j in jobs if isinstance(j, dict)):
        if job.get("name") == job_name:
            try:
                return Pose.model_validate(job.get("pick")).matrix()
            except ValidationError as exc:
                raise ShelfbotError(
                    f"{task_yaml}: job {job_name!r} field pick: {exc.errors()[0]['msg']}"
                ) from None
    raise UnknownJobError(job_name, [j.get("name") for j in jobs if isinstance(j, dict)])


def pose_from_rpy(rpy: tuple[float, float, float]) -> np.ndarray:
    """T (4, 4) of roll, pitch, yaw [rad] (the configs' convention), at the origin."""
    return Pose(xyz=[0.0, 0.0, 0.0], rpy=list(rpy)).matrix()
