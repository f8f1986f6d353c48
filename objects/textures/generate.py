"""Regenerate the shipped products' face textures and pre-grasp reference images.

    .venv/bin/python objects/textures/generate.py

Textures are synthetic packaging art (a colour, the product name, and shapes
rich in corners so keypoint matching has something to hold on to). Reference
images are pinhole renders of the textured box from each pre-grasp pose with
the cell's camera intrinsics: what `shelfbot objects capture` will produce on
the simulator once it exists. Needs matplotlib (the dev extra).
"""

from __future__ import annotations

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pinocchio as pin  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
from runner.config.cell import CellConfig  # noqa: E402
from runner.config.object import ObjectConfig  # noqa: E402
from runner.config.yaml_source import read_yaml  # noqa: E402

PX_PER_M = 2000  # texture resolution
# face -> (centre in object frame / size, u axis, v axis, outward normal), box frame at bottom-face centre
FACES = {
    "front": ((0.5, 0, 0.5), (0, 1, 0), (0, 0, -1), (1, 0, 0)),
    "back": ((-0.5, 0, 0.5), (0, -1, 0), (0, 0, -1), (-1, 0, 0)),
    "left": ((0, 0.5, 0.5), (-1, 0, 0), (0, 0, -1), (0, 1, 0)),
    "right": ((0, -0.5, 0.5), (1, 0, 0), (0, 0, -1), (0, -1, 0)),
    "top": ((0, 0, 1), (0, 1, 0), (1, 0, 0), (0, 0, 1)),
}


def face_size(size: np.ndarray, face: str) -> tuple[float, float]:
    """Width along u and height along v of a face [m]."""
    _, u, v, _ = FACES[face]
    return float(np.abs(np.array(u)) @ size), float(np.abs(np.array(v)) @ size)


def make_texture(name: str, face: str, w: float, h: float, seed: int) -> np.ndarray:
    """Synthetic packaging art for one face. Shape (rows, cols, 3), floats in [0, 1]."""
    rng = np.random.default_rng(seed)
    fig = plt.figure(figsize=(w * 10, h * 10), dpi=PX_PER_M / 10)
    ax = fig.add_axes((0, 0, 1, 1))
    ax.set_xlim(0, w)
    ax.set_ylim(0, h)
    ax.axis("off")
    fig.patch.set_facecolor(rng.uniform(0.3, 0.9, 3))
    for _ in range(25):
        x, y, s = rng.uniform(0, w), rng.uniform(0, h), rng.uniform(0.004, 0.015)
        shape = plt.Rectangle((x, y), s, s * rng.uniform(0.5, 2), angle=rng.uniform(0, 90),
                              color=rng.uniform(0, 1, 3)) if rng.random() < 0.5 else \
            plt.Circle((x, y), s / 2, color=rng.uniform(0, 1, 3))
        ax.add_patch(shape)
    ax.text(w / 2, h / 2, name, ha="center", va="center", rotation=0 if w > h else 90,
            fontsize=min(w, h) * 260, weight="bold", color="white")
    ax.text(w / 2, h * 0.1, face, ha="center", fontsize=min(w, h) * 80, color="black")
    fig.canvas.draw()
    img = np.asarray(fig.canvas.buffer_rgba())[..., :3] / 255.0
    plt.close(fig)
    return img


def T_grasp_camera(urdf: Path, grasp_frame: str, camera_frame: str) -> np.ndarray:
    """Camera pose in the grasp frame, fixed by the URDF. Shape (4, 4)."""
    model = pin.buildModelFromUrdf(str(urdf))
    data = model.createData()
    pin.framesForwardKinematics(model, data, pin.neutral(model))
    T_w_g = data.oMf[model.getFrameId(grasp_frame)]
    T_w_c = data.oMf[model.getFrameId(camera_frame)]
    return (T_w_g.inverse() * T_w_c).homogeneous


def render(product: ObjectConfig, textures: dict[str, np.ndarray], T_object_camera: np.ndarray,
           cam) -> np.ndarray:
    """Pinhole render of the textured box (nearest texel, depth test). Shape (H, W, 3)."""
    size = np.array(product.geometry.size)
    H, W = cam.height, cam.width
    v, u = np.mgrid[0:H, 0:W]
    rays_c = np.stack([(u - cam.cx) / cam.fx, (v - cam.cy) / cam.fy, np.ones_like(u, float)], -1)
    R, o = T_object_camera[:3, :3], T_object_camera[:3, 3]
    rays = rays_c @ R.T  # (H, W, 3) in the object frame
    image, depth = np.full((H, W, 3), 0.55), np.full((H, W), np.inf)
    for face, tex in textures.items():
        c, fu, fv, n = (np.array(a, float) for a in FACES[face])
        centre, n = c * size, n
        denom = rays @ n
        with np.errstate(divide="ignore", invalid="ignore"):
            t = ((centre - o) @ n) / denom
        p = o + rays * t[..., None] - centre
        fw, fh = face_size(size, face)
        a, b = p @ fu / fw + 0.5, p @ fv / fh + 0.5
        hit = (t > 0) & (t < depth) & (denom < 0) & (a >= 0) & (a < 1) & (b >= 0) & (b < 1)
        rows, cols = (b[hit] * tex.shape[0]).astype(int), (a[hit] * tex.shape[1]).astype(int)
        image[hit], depth[hit] = tex[rows, cols], t[hit]
    return image


def main() -> None:
    """Write textures/ and images/ for every shipped product."""
    cell_src = read_yaml(ROOT / "cells/action_cube.yaml")
    cell = CellConfig.model_validate(cell_src.data)
    T_g_c = T_grasp_camera(ROOT / "cells" / cell.robot.urdf, cell.robot.grasp_frame, cell.robot.camera_frame)
    for i, path in enumerate(sorted((ROOT / "objects").glob("*.yaml"))):
        product = ObjectConfig.model_validate(read_yaml(path).data)
        size = np.array(product.geometry.size)
        textures = {}
        for j, face in enumerate(FACES):
            tex = make_texture(product.name, face, *face_size(size, face), seed=100 * i + j)
            textures[face] = tex
            out = ROOT / "objects" / "textures" / product.name / f"{face}.png"
            out.parent.mkdir(parents=True, exist_ok=True)
            plt.imsave(out, tex)
        for grasp in product.grasps:
            T_o_c = grasp.pregrasp.pose.matrix() @ T_g_c
            out = ROOT / "objects" / "images" / product.name / f"{grasp.name}.png"
            out.parent.mkdir(parents=True, exist_ok=True)
            plt.imsave(out, np.clip(render(product, textures, T_o_c, cell.camera), 0, 1))
            print(f"wrote {out.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
