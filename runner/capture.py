"""`shelfbot objects capture NAME`: the pre-grasp reference views of a product, rendered on the simulator.

The thesis acquires s* "offline by bringing by hand the robot in the desired pregrasp pose"
(4.3.1); here the product stands on the cell's tray at a nominal pose (label towards the
robot), the arm goes by IK to each pre-grasp pose, and the eye-in-hand camera's RGB-D frame
is stored: `<image>` (8-bit RGB PNG) and `<image stem>.depth.png` (16-bit PNG, DEPTH_UNIT per
count, 0 = no return), at the paths the product YAML names (`pregrasp.image`, `pregrasp.depth`).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from runner.backends.sim.object_truth import box_size
from runner.backends.sim.sim_backend import SimBackend
from runner.config.exceptions import ConfigError
from runner.config.object import ObjectConfig
from runner.config.yaml_source import read_yaml
from runner.exceptions import ShelfbotError
from runner.planning.ik import ik_solutions
from runner.robot import Robot, rot_z

DEPTH_UNIT = 1e-4  # [m] per count of the 16-bit depth PNG: 0.1 mm, up to 6.5 m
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
        super().__init__(f"no product {name!r} in the library; products: {', '.join(sorted(valid)) or '(none)'}")
        self.name, self.valid = name, sorted(valid)


@dataclass(frozen=True, eq=False)
class CapturedView:
    """One stored view: grasp name, files written, camera pose T_world_camera (4, 4), arm q (7,) [rad]."""

    grasp: str
    image: Path
    depth: Path
    T_world_camera: np.ndarray
    q: np.ndarray


def depth_path_for(image: Path) -> Path:
    """The default depth file beside a reference image: images/P_A/top.png -> images/P_A/top.depth.png."""
    return image.with_name(f"{image.stem}.depth.png")


def write_depth(path: Path, depth: np.ndarray) -> None:
    """Depth [m] (h, w) as a 16-bit PNG in DEPTH_UNIT counts."""
    counts = np.clip(np.round(np.nan_to_num(depth) / DEPTH_UNIT), 0, np.iinfo(np.uint16).max).astype(np.uint16)
    if not cv2.imwrite(str(path), counts, [cv2.IMWRITE_PNG_COMPRESSION, 9]):
        raise OSError(f"cannot write {path}")


def read_depth(path: Path) -> np.ndarray:
    """Depth [m] float32 (h, w) from a 16-bit PNG written by write_depth."""
    counts = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if counts is None or counts.dtype != np.uint16 or counts.ndim != 2:
        raise OSError(f"{path} is not a 16-bit single-channel depth PNG")
    return (counts.astype(np.float32) * DEPTH_UNIT).astype(np.float32)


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
        if isinstance(data, dict) and data.get("kind") == "object" and isinstance(data.get("name"), str):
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
        pregrasp["depth"] = str(base / pregrasp["depth"]) if "depth" in pregrasp else str(depth_path_for(image))
    return ObjectConfig.model_validate(data)


def tray_poses(cell, product: ObjectConfig, count: int = 5) -> list[np.ndarray]:
    """Candidate T_world_object (4, 4) on the cell's tray, front face towards the robot, nearest first.

    Several, from the tray's near edge to its far edge: the top pre-grasps of tall products
    are out of reach over the far half and the front pre-grasps too close over the near one.
    The reference view is the camera relative to the object, so where it was taken is free.
    """
    trays = [f for f in cell.fixtures if getattr(f, "type", "") == "tray"]
    if not trays:
        raise ShelfbotError(f"cell {cell.name!r} has no tray to capture products on")
    tray = trays[0]
    T_world_top = tray.T_world_top()
    to_base = np.linalg.solve(T_world_top, np.append(cell.robot.base.matrix()[:3, 3], 1.0))[:2]
    axis = int(np.argmax(np.abs(to_base)))
    room = max(tray.size[axis] / 2 - box_size(product.geometry)[0] / 2 - TRAY_MARGIN, 0.0)
    poses = []
    for offset in np.linspace(room, -room, count) * np.sign(to_base[axis]):
        T_top_object = rot_z(float(np.arctan2(to_base[1], to_base[0])))
        T_top_object[axis, 3] = offset
        poses.append(T_world_top @ T_top_object)
    return poses


def pregrasp_configuration(robot: Robot, cell, grasp, T_world_object: np.ndarray,
                           rng: np.random.Generator) -> np.ndarray | None:
    """Arm angles (7,) [rad] putting the grasp frame at the grasp's pre-grasp, or None when out of reach."""
    T_base_pregrasp = np.linalg.solve(cell.robot.base.matrix(), T_world_object @ grasp.pregrasp.pose.matrix())
    template = robot.full_q(np.asarray(cell.robot.home))
    solutions = ik_solutions(robot, cell.robot.grasp_frame, T_base_pregrasp, template, robot.index.arm, rng)
    return solutions[0][robot.index.arm] if solutions else None


def reach(backend: SimBackend, q: np.ndarray) -> None:
    """Stream q (7,) [rad] and let the arm settle on it."""
    backend.command_joint_positions(q)
    deadline = backend.time() + SETTLE_TIMEOUT
    while backend.time() < deadline and np.max(np.abs(backend.joint_state().position - q)) > SETTLE_TOLERANCE:
        backend.advance(0.1)


def averaged_frame(backend: SimBackend, frames: int, period: float) -> tuple[np.ndarray, np.ndarray]:
    """Mean RGB uint8 (h, w, 3) and mean depth [m] (h, w) of `frames` consecutive frames."""
    rgb, depth, seen = None, None, None
    for _ in range(frames):
        backend.advance(period)
        image = backend.rgbd()
        valid = image.depth > 0
        rgb = image.rgb.astype(float) if rgb is None else rgb + image.rgb
        depth = np.where(valid, image.depth, 0.0) if depth is None else depth + np.where(valid, image.depth, 0.0)
        seen = valid.astype(int) if seen is None else seen + valid
    mean_depth = np.where(seen == frames, depth / np.maximum(seen, 1), 0.0)  # edge pixels: no return
    return np.clip(np.round(rgb / frames), 0, 255).astype(np.uint8), mean_depth


def denoised_depth(depth: np.ndarray) -> np.ndarray:
    """5x5 median of a depth image [m] (h, w): flattens the residual noise on faces, keeps their edges.

    Medians keep planes planar to well under DEPTH_UNIT at these slopes, and the residual
    noise would otherwise make the 16-bit PNG incompressible.
    """
    counts = np.clip(np.round(depth / DEPTH_UNIT), 0, np.iinfo(np.uint16).max).astype(np.uint16)
    return cv2.medianBlur(counts, 5).astype(np.float32) * DEPTH_UNIT


def capture_view(robot: Robot, cell, product: ObjectConfig, grasp, rng: np.random.Generator,
                 seed: int = 0) -> CapturedView:
    """Bring the arm to the grasp's pre-grasp by IK, put the product on the tray, render, write the files.

    A fresh simulator per view, and the product put down once the arm is there: passing
    through it on the way, the open fingers could close around it and pick it.
    """
    for T_world_object in tray_poses(cell, product):
        q = pregrasp_configuration(robot, cell, grasp, T_world_object, rng)
        if q is not None:
            break
    else:
        raise CaptureError(product.name, grasp.name, "the pre-grasp pose is out of the arm's reach "
                           "everywhere on the tray")
    backend = SimBackend.from_cell(cell, seed=seed)
    reach(backend, q)
    backend.add_product(product.name, product, T_world_object)
    rgb, depth = averaged_frame(backend, FRAMES, 1.0 / cell.camera.rate)
    depth = denoised_depth(depth)
    image, depth_file = Path(grasp.pregrasp.image), Path(grasp.pregrasp.depth)
    image.parent.mkdir(parents=True, exist_ok=True)
    if not cv2.imwrite(str(image), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR), [cv2.IMWRITE_PNG_COMPRESSION, 9]):
        raise CaptureError(product.name, grasp.name, f"cannot write {image}")
    write_depth(depth_file, depth)
    if backend.events():
        raise CaptureError(product.name, grasp.name, f"the scene changed while capturing: {backend.events()}")
    T_world_camera = backend.sim.arm.T_world_frame(cell.robot.camera_frame)
    return CapturedView(grasp.name, image, depth_file, T_world_camera, backend.joint_state().position)


def capture_product(cell, product_yaml: Path, seed: int = 0) -> list[CapturedView]:
    """Render and write the reference views of every grasp of the product in `product_yaml`.

    cell: a validated runner.config.cell.CellConfig. Returns the views in the order of the grasps.
    """
    product = load_for_capture(Path(product_yaml))
    robot = Robot.load(cell.robot.urdf)
    rng = np.random.default_rng(seed)
    return [capture_view(robot, cell, product, g, rng, seed) for g in product.grasps]
