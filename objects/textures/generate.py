"""Regenerate the shipped products' face textures.

    .venv/bin/python objects/textures/generate.py

Textures are synthetic packaging art (a colour, the product name, and shapes
rich in corners so keypoint matching has something to hold on to). The
pre-grasp reference images and depths are not made here: `shelfbot objects
capture NAME` renders them on the simulator (runner/backends/sim/capture.py). Needs
matplotlib (the dev extra).
"""

from __future__ import annotations

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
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
        shape = (
            plt.Rectangle(
                (x, y),
                s,
                s * rng.uniform(0.5, 2),
                angle=rng.uniform(0, 90),
                color=rng.uniform(0, 1, 3),
            )
            if rng.random() < 0.5
            else plt.Circle((x, y), s / 2, color=rng.uniform(0, 1, 3))
        )
        ax.add_patch(shape)
    ax.text(
        w / 2,
        h / 2,
        name,
        ha="center",
        va="center",
        rotation=0 if w > h else 90,
        fontsize=min(w, h) * 260,
        weight="bold",
        color="white",
    )
    ax.text(w / 2, h * 0.1, face, ha="center", fontsize=min(w, h) * 80, color="black")
    fig.canvas.draw()
    img = np.asarray(fig.canvas.buffer_rgba())[..., :3] / 255.0
    plt.close(fig)
    return img


def main() -> None:
    """Write textures/ for every shipped product."""
    for i, path in enumerate(sorted((ROOT / "objects").glob("*.yaml"))):
        product = ObjectConfig.model_validate(read_yaml(path).data)
        size = np.array(product.geometry.size)
        for j, face in enumerate(FACES):
            tex = make_texture(product.name, face, *face_size(size, face), seed=100 * i + j)
            out = ROOT / "objects" / "textures" / product.name / f"{face}.png"
            out.parent.mkdir(parents=True, exist_ok=True)
            plt.imsave(out, tex)
            print(f"wrote {out.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
