"""A grasp validates only when both pads press on opposite faces of the product, and the grip carries it."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from runner.config import ConfigLoader
from runner.config.cell import CellConfig
from runner.config.grasp_check import (
    box_contact,
    contact_radius,
    cylinder_contact,
    grasp_issues,
    weight_issues,
)
from runner.config.object import BoxGeometry, CylinderGeometry
from runner.config.yaml_source import read_yaml
from runner.registry import SkillRegistry
from tests.shipped import shipped_cell

REPO = Path(__file__).resolve().parents[2]
PROJECT = Path(__file__).parent / "project"
CAN = CylinderGeometry(radius=0.033, height=0.12)
A = 0.0087  # a pad's contact patch radius at 10 N [m]
ACROSS_Y = np.array([0.0, 1.0, 0.0])
ALONG_Z = np.array([0.0, 0.0, 1.0])


@pytest.fixture(scope="module")
def loader() -> ConfigLoader:
    return ConfigLoader(SkillRegistry.default())


def loaded(loader: ConfigLoader, path: Path):
    return read_yaml(path), loader.load(path)


def test_the_patch_radius_is_the_radius_model_at_the_largest_force():
    cell = CellConfig(kind="cell", name="c", robot=shipped_cell().robot)
    assert contact_radius(cell) == pytest.approx(0.004824 * 10.0**0.2545)
    assert contact_radius(cell) == pytest.approx(A, abs=1e-4)


def test_every_shipped_grasp_works_with_the_shipped_cell(loader: ConfigLoader):
    task = loader.load_task(REPO / "tasks" / "refill.yaml")
    for name, path in task.product_files.items():
        src = read_yaml(path)
        assert grasp_issues(src, task.products[name], task.cell) == [], name
        assert weight_issues(src, task.products[name], task.cell, 1.1) == [], name


def test_thesafety_gain_decides_whether_a_product_is_too_heavy(loader: ConfigLoader):
    src, product = loaded(loader, PROJECT / "bad" / "products" / "too_heavy.yaml")
    cell = loader.load(PROJECT / "cells" / "cell.yaml")
    assert weight_issues(src, product, cell, 1.0) == []  # 13.2 N of weight on a 14 N grip
    [issue] = weight_issues(src, product, cell, 1.1)
    assert (issue.line, issue.field) == (8, "mass")


def test_thesafety_gain_is_the_pipelines_and_1_without_a_grasp_law(loader: ConfigLoader):
    grip = loader.load(PROJECT / "tasks" / "pipelines" / "grip.yaml")
    plain = loader.load(PROJECT / "tasks" / "pipelines" / "pipe.yaml")
    gains = (loader.safety_gain(grip), loader.safety_gain(plain), loader.safety_gain(None))
    assert gains == (1.1, 1.0, 1.0)


def test_a_can_held_across_its_diameter_works_and_off_its_axis_does_not():
    centred = cylinder_contact(CAN, np.array([0.0, 0.0, 0.06]), ACROSS_Y, A)
    assert (centred.faces, centred.width, centred.problems) == (
        "side, across the diameter",
        0.066,
        [],
    )
    [off] = cylinder_contact(CAN, np.array([0.02, 0.0, 0.06]), ACROSS_Y, A).problems
    assert off.startswith("grasp point [0.02, 0, 0.06] is 20.0 mm off the cylinder's axis")


def test_a_can_held_across_its_diameter_near_its_top_overhangs_the_top_edge():
    [problem] = cylinder_contact(CAN, np.array([0.0, 0.0, 0.115]), ACROSS_Y, A).problems
    assert problem.startswith(
        "the pads' contact patch (radius 8.7 mm at gripper.max_force) overhangs the top edge"
    )


def test_a_can_held_across_its_end_faces_must_keep_the_patch_inside_the_rim():
    assert cylinder_contact(CAN, np.array([0.01, 0.0, 0.06]), ALONG_Z, A).problems == []
    [problem] = cylinder_contact(CAN, np.array([0.03, 0.0, 0.06]), ALONG_Z, A).problems
    assert problem.endswith("overhangs the rim of the end faces by 5.7 mm")
    [beside] = cylinder_contact(CAN, np.array([0.05, 0.0, 0.06]), ALONG_Z, A).problems
    assert beside == (
        "grasp point [0.05, 0, 0.06] lies 0.017 m beside the cylinder: "
        "the pads would close on nothing"
    )


def test_a_can_squeezed_at_45_degrees_is_refused():
    tilted = np.array([0.0, np.sin(np.pi / 4), np.cos(np.pi / 4)])
    [problem] = cylinder_contact(CAN, np.array([0.0, 0.0, 0.06]), tilted, A).problems
    assert problem.startswith("the closing axis (grasp z) is 45 deg off the cylinder's axis")


def test_a_box_grasp_centred_beyond_a_face_along_the_closing_axis_is_refused():
    box = BoxGeometry(size=[0.05, 0.07, 0.14])
    assert box_contact(box, np.array([0.0, 0.0, 0.07]), ACROSS_Y, A).problems == []
    [problem] = box_contact(box, np.array([0.0, -0.04, 0.07]), ACROSS_Y, A).problems
    assert problem == (
        "grasp point [0, -0.04, 0.07] lies 0.005 m beyond the product's right face, "
        "outside the product along the closing axis"
    )
