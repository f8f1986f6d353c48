"""The eye-in-hand camera: textured faces by homography, depth by ray-plane, z-buffer, noise."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from runner.backends.sim.camera import (
    Camera,
    CameraParams,
    homography,
    packed,
    row_spans,
    texels,
)
from runner.backends.sim.scene import Product, Scene
from runner.config.fixture import BoxFixture
from runner.config.loader import ConfigLoader
from runner.config.types import Pose
from runner.registry import SkillRegistry

ROOT = Path(__file__).resolve().parents[2]
# Optical frame looking along world -x: x_cam = +y_world, y_cam = -z_world, z_cam = -x_world.
R_LOOK_MINUS_X = np.column_stack([[0.0, 1.0, 0.0], [0.0, 0.0, -1.0], [-1.0, 0.0, 0.0]])


@pytest.fixture(scope="module")
def product_config():
    loader = ConfigLoader(SkillRegistry())
    product = loader.load(ROOT / "objects" / "P_A.yaml", "object")
    assert product is not None, loader.issues
    return product


def look_at_front(distance: float) -> np.ndarray:
    """Camera `distance` [m] in front of P_A's front face (P_A at the origin), at half its height."""
    T = np.eye(4)
    T[:3, :3] = R_LOOK_MINUS_X
    T[:3, 3] = [0.025 + distance, 0.0, 0.07]
    return T


def test_homography_maps_the_four_points() -> None:
    src = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], dtype=float)
    dst = np.array([[10, 5], [50, 8], [45, 60], [12, 40]], dtype=float)
    H = homography(src, dst)
    mapped = np.c_[src, np.ones(4)] @ H.T
    assert np.allclose(mapped[:, :2] / mapped[:, 2:], dst)


def test_the_front_texture_is_seen_where_and_how_far_it_is(product_config) -> None:
    scene = Scene([], [Product("pa", product_config, np.eye(4))])
    image = Camera(CameraParams(rgb_noise=0.0, depth_noise=0.0), np.random.default_rng(0)).render(
        look_at_front(0.3), scene, 0.0, "camera_optical_frame"
    )
    texture = np.asarray(Image.open(product_config.sim.textures["front"]).convert("RGB"))
    centre = image.rgb[240, 320].astype(int)
    assert np.abs(centre - texture[texture.shape[0] // 2, texture.shape[1] // 2]).max() <= 3
    assert image.depth[240, 320] == pytest.approx(0.3, abs=1e-3)
    half_width_px = 615.0 * 0.035 / 0.3  # the face spans 7 cm across at 0.3 m
    assert image.depth[240, int(320 + half_width_px) + 3] == 0.0  # beyond the edge: no return
    assert image.depth[240, int(320 + half_width_px) - 3] > 0.0


def test_nearer_faces_hide_farther_ones(product_config) -> None:
    wall = BoxFixture(
        type="box", name="wall", pose=Pose(xyz=[-0.2, 0.0, 0.0]), size=[0.02, 1.0, 0.5]
    )
    scene = Scene([wall], [Product("pa", product_config, np.eye(4))])
    image = Camera(CameraParams(rgb_noise=0.0, depth_noise=0.0), np.random.default_rng(0)).render(
        look_at_front(0.3), scene, 0.0, "camera_optical_frame"
    )
    assert image.depth[240, 320] == pytest.approx(
        0.3, abs=1e-3
    )  # the product, not the wall behind it
    assert image.depth[240, 600] == pytest.approx(
        0.3 + 0.025 + 0.19, abs=2e-3
    )  # the wall beside it


def test_faces_behind_the_camera_are_not_drawn(product_config) -> None:
    scene = Scene([], [Product("pa", product_config, np.eye(4))])
    T = look_at_front(0.3)
    T[:3, :3] = -T[:3, :3] @ np.diag([1.0, -1.0, 1.0])  # turned around (still right-handed)
    image = Camera(CameraParams(), np.random.default_rng(0)).render(
        T, scene, 0.0, "camera_optical_frame"
    )
    assert not np.any(image.depth > 0)


def test_row_spans_are_the_pixels_whose_texture_coordinates_fall_in_the_texture() -> None:
    """The per-row bounds of the four half-planes select what a per-pixel test of H's mapping selects."""
    rng = np.random.default_rng(4)
    u, v = np.arange(200) + 0.5, np.arange(150) + 0.5
    for _ in range(20):
        image = np.array([[20, 15], [180, 25], [170, 140], [30, 120]], float) + rng.uniform(
            -15, 15, (4, 2)
        )
        H = homography(image, np.array([[0, 0], [90, 0], [90, 60], [0, 60]], dtype=float))
        H = H * np.sign(H[2] @ np.append(image[0], 1.0))
        w = H[2, 0] * u + H[2, 1] * v[:, None] + H[2, 2]
        tu = (H[0, 0] * u + H[0, 1] * v[:, None] + H[0, 2]) / w
        tv = (H[1, 0] * u + H[1, 1] * v[:, None] + H[1, 2]) / w
        inside = (tu >= 0) & (tu < 90) & (tv >= 0) & (tv < 60) & (w > 0)
        first, stop = row_spans(H, u, v, (90, 60))
        columns = np.arange(len(u))
        assert np.array_equal((columns >= first[:, None]) & (columns < stop[:, None]), inside)


def test_boxes_out_of_view_leave_the_frame_as_it_was(product_config) -> None:
    """Culling boxes wholly outside the view pyramid (or behind the camera) changes no pixel."""
    behind = BoxFixture(
        type="box", name="behind", pose=Pose(xyz=[0.6, 0.0, 0.07]), size=[0.05, 0.05, 0.05]
    )
    aside = BoxFixture(
        type="box", name="aside", pose=Pose(xyz=[0.0, 2.0, 0.07]), size=[0.05, 0.05, 0.05]
    )
    params = CameraParams(rgb_noise=0.0, depth_noise=0.0)
    product = Product("pa", product_config, np.eye(4))
    alone = Camera(params, np.random.default_rng(0)).render(
        look_at_front(0.3), Scene([], [product]), 0.0, "c"
    )
    camera = Camera(params, np.random.default_rng(0))
    assert not camera._in_view(
        np.linalg.inv(look_at_front(0.3)), behind.pose.matrix(), np.full(3, 0.05), np.zeros(3)
    )
    crowded = camera.render(look_at_front(0.3), Scene([behind, aside], [product]), 0.0, "c")
    assert np.array_equal(alone.rgb, crowded.rgb) and np.array_equal(alone.depth, crowded.depth)


def test_packed_texels_are_the_rgb_texels_at_the_truncated_clamped_coordinates() -> None:
    """The 4-byte gather gives the colours of indexing the RGB texture itself."""
    rng = np.random.default_rng(7)
    texture = rng.integers(0, 256, (60, 90, 3), dtype=np.uint8)
    tu, tv = rng.uniform(-20, 110, (40, 50)), rng.uniform(-20, 80, (40, 50))
    want = texture[np.clip(tv.astype(int), 0, 59), np.clip(tu.astype(int), 0, 89)]
    assert np.array_equal(texels(packed(texture), tu, tv), want)
