"""`shelfbot objects capture`: a product YAML plus one command gives valid reference views."""

from __future__ import annotations

import shutil
from pathlib import Path

import cv2
import numpy as np
import pytest
from typer.testing import CliRunner

from runner.backends.sim.capture import (
    UnknownJobError,
    UnknownProductError,
    averaged_frame,
    capture_product,
    job_pick_pose,
    load_for_capture,
    pose_from_rpy,
    pregrasp_configuration,
    product_file,
    reach,
)
from runner.backends.sim.sim_backend import SimBackend
from runner.cli import app
from runner.config.loader import ConfigLoader
from runner.reference_image import DEPTH_UNIT, depth_path_for, read_depth, write_depth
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
    assert before.load(path, "object") is None and any(
        "file not found" in i.message for i in before.issues
    )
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


def lying_product(tmp_path):
    """examples/objects/P_B_lying.yaml (P_B knocked over, 4.4.3) and P_B's textures in a fresh project folder."""
    shutil.copytree(
        ROOT / "objects" / "textures" / "P_B", tmp_path / "objects" / "textures" / "P_B"
    )
    (tmp_path / "examples" / "objects").mkdir(parents=True)
    return Path(
        shutil.copy(
            ROOT / "examples" / "objects" / "P_B_lying.yaml", tmp_path / "examples" / "objects"
        )
    )


def live_view(cell, robot, path, T_world_object) -> np.ndarray:
    """BGR image the camera sees at the product's first pre-grasp with the product at T_world_object."""
    product = load_for_capture(path)
    q = pregrasp_configuration(
        robot, cell, product.grasps[0], T_world_object, np.random.default_rng(0)
    )
    backend = SimBackend.from_cell(cell, seed=1)
    reach(backend, q)
    backend.add_product(product.name, product, T_world_object)
    rgb, _ = averaged_frame(backend, 4, 1.0 / cell.camera.rate)
    return cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR).astype(int)


@pytest.mark.slow
def test_a_product_captured_lying_looks_like_it_will_at_its_pick_pre_grasp_and_standing_it_does_not(
    tmp_path, cell, robot
):
    """Experiment 3's knocked-over P_B: captured in the job's orientation elsewhere on the tray, the view
    is the one the camera gets at the job's pre-grasp; captured standing (the default), the tray is under
    another face and the view is a different image."""
    path = lying_product(tmp_path)
    task = ROOT / "examples" / "tasks" / "pick_and_place" / "exp3_pb_knocked_over.yaml"
    T_pick = job_pick_pose(task, "exp3")
    live = live_view(cell, robot, path, T_pick)
    lying = capture_product(cell, path, T_world_object=pose_from_rpy((0.0, 1.5707963, 3.1415927)))[
        0
    ]
    assert np.mean(np.abs(cv2.imread(str(lying.image)).astype(int) - live)) < 5.0
    standing = capture_product(cell, path)[0]
    assert np.mean(np.abs(cv2.imread(str(standing.image)).astype(int) - live)) > 30.0
    after = ConfigLoader(
        SkillRegistry(), root=tmp_path
    )  # its textures are in the project's objects/
    assert after.load(path, "object") is not None, after.issues


def test_capture_at_a_job_pose_names_the_jobs_when_the_job_is_unknown(tmp_path):
    task = ROOT / "examples" / "tasks" / "pick_and_place" / "exp3_pb_knocked_over.yaml"
    with pytest.raises(UnknownJobError) as unknown:
        job_pick_pose(task, "exp9")
    assert unknown.value.valid == ["exp3"]


def test_the_cli_captures_at_a_job_pick_pose_and_refuses_a_pose_with_a_job(tmp_path, monkeypatch):
    path = lying_product(tmp_path)
    task = ROOT / "examples" / "tasks" / "pick_and_place" / "exp3_pb_knocked_over.yaml"
    base = [
        "objects",
        "capture",
        "P_B_lying",
        "--library",
        str(path.parent),
        "--cell",
        str(ROOT / "cells" / "action_cube.yaml"),
    ]
    refused = CliRunner().invoke(
        app, [*base, "--task", str(task), "--job", "exp3", "--pose", "0", "0", "0"]
    )
    assert refused.exit_code == 2 and "not with --pose" in refused.output
    done = CliRunner().invoke(app, [*base, "--task", str(task), "--job", "exp3"])
    assert done.exit_code == 0, done.output
    assert (path.parent / "images" / "P_B_lying" / "top_camera_up.depth.png").exists()
    unknown = CliRunner().invoke(app, [*base, "--task", str(task), "--job", "exp9"])
    assert unknown.exit_code == 2 and "jobs: exp3" in unknown.output
