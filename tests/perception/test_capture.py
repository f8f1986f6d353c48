"""`shelfbot objects capture`: a product YAML plus one command gives valid reference views."""

from __future__ import annotations

import shutil

import cv2
import numpy as np
import pytest

from runner.capture import (DEPTH_UNIT, UnknownProductError, capture_product, depth_path_for, product_file,
                            read_depth, write_depth)
from runner.config.loader import ConfigLoader
from runner.registry import SkillRegistry

from tests.perception.conftest import ROOT


def product_without_images(tmp_path, name: str):
    """objects/<name>.yaml and its textures copied into a fresh project folder, no reference views."""
    objects = tmp_path / "objects"
    shutil.copytree(ROOT / "objects" / "textures" / name, objects / "textures" / name)
    shutil.copy(ROOT / "objects" / f"{name}.yaml", objects / f"{name}.yaml")
    return objects / f"{name}.yaml"


@pytest.mark.slow
def test_captured_views_validate_and_match_the_shipped_ones(tmp_path, cell):
    """Before capture the product is invalid (its images are missing); after, it loads cleanly,
    and the views equal the shipped ones (capture is deterministic, the shipped files are current)."""
    path = product_without_images(tmp_path, "P_A")
    before = ConfigLoader(SkillRegistry())
    assert before.load(path, "object") is None and any("file not found" in i.message for i in before.issues)
    views = capture_product(cell, path)
    after = ConfigLoader(SkillRegistry())
    product = after.load(path, "object")
    assert product is not None, after.issues
    for view, grasp in zip(views, product.grasps):
        assert view.image == grasp.pregrasp.image and view.depth == grasp.pregrasp.depth
        rgb = cv2.imread(str(view.image))
        shipped = cv2.imread(str(ROOT / "objects" / "images" / "P_A" / f"{grasp.name}.png"))
        assert rgb.shape == (cell.camera.height, cell.camera.width, 3)
        assert np.mean(np.abs(rgb.astype(int) - shipped)) < 1.0
        depth = read_depth(view.depth)
        assert 0.05 < np.median(depth[depth > 0]) < 0.5  # the product, a hand's length away


def test_depth_png_round_trip_keeps_a_tenth_of_a_millimetre(tmp_path):
    rng = np.random.default_rng(2)
    depth = rng.uniform(0.05, 2.0, (48, 64)).astype(np.float32)
    depth[0, :5] = 0.0  # no return stays no return
    path = depth_path_for(tmp_path / "view.png")
    write_depth(path, depth)
    assert path.name == "view.depth.png"
    assert np.abs(read_depth(path) - depth).max() <= DEPTH_UNIT / 2 + 1e-7
    assert (read_depth(path)[0, :5] == 0).all()


def test_a_new_product_is_found_by_name_before_its_views_exist(tmp_path):
    path = product_without_images(tmp_path, "P_A")
    assert product_file(tmp_path / "objects", "P_A") == path
    with pytest.raises(UnknownProductError) as unknown:
        product_file(tmp_path / "objects", "P_Z")
    assert unknown.value.valid == ["P_A"]
