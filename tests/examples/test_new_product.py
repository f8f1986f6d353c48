"""Adding a product is one YAML file and its images: a new box is captured, validated, picked and placed, no code."""

from __future__ import annotations

import shutil
from pathlib import Path

from runner.backends.sim.capture import capture_product
from runner.config import ConfigLoader
from runner.execution.task_run import run_task
from runner.registry import SkillRegistry

REPO = Path(__file__).resolve().parents[2]

PRODUCT = """kind: object
name: biscuit_box
description: "A product the repository does not ship"
geometry:
  type: box
  size: [0.055, 0.068, 0.16]
mu: 0.74
beta_A: 3.0e+05
com: [0, 0, 0.08]
mass: 0.17
grasps:
  - name: front
    pose: {xyz: [0, 0, 0.12], rpy: [1.5707963, 0, 3.1415927]}
    pregrasp:
      pose: {xyz: [0.12, 0, 0.12], rpy: [1.5707963, 0, 3.1415927]}
      image: images/biscuit_box/front.png
sim:
  mass: 0.17
  com: [0, 0.002, 0.079]
  mu: 0.76
  beta_A: 3.1e+05
  textures: {front: textures/biscuit_box/front.png, back: textures/biscuit_box/back.png,
             left: textures/biscuit_box/left.png, right: textures/biscuit_box/right.png,
             top: textures/biscuit_box/top.png}
"""

TASK = """kind: task
name: biscuits
cell: ../cells/action_cube.yaml
pipeline: pipelines/pick_and_place.yaml
products: [../objects]
planner: {planner: RRTConnect, time_limit: 2.0, seed: 3}
jobs:
  - name: biscuits_left_top
    product: biscuit_box
    pick: {xyz: [0.84, -0.08, 0.04], rpy: [0, 0, 3.1415927]}
    place: {fixture: left_shelf, layer: top, facing: center}
"""


def project(root: Path) -> Path:
    """A user's project: the shipped cell and pipeline, a new product (P_A's textures copied), a task naming it."""
    shutil.copytree(REPO / "cells", root / "cells")
    (root / "tasks" / "pipelines").mkdir(parents=True)
    shutil.copy(REPO / "tasks" / "pipelines" / "pick_and_place.yaml", root / "tasks" / "pipelines")
    shutil.copytree(
        REPO / "objects" / "textures" / "P_A", root / "objects" / "textures" / "biscuit_box"
    )
    (root / "objects" / "biscuit_box.yaml").write_text(PRODUCT)
    (root / "tasks" / "biscuits.yaml").write_text(TASK)
    return root / "tasks" / "biscuits.yaml"


def test_a_new_product_is_captured_validated_and_placed_with_no_code_change(tmp_path) -> None:
    task = project(tmp_path)
    registry = SkillRegistry.default()
    cell = ConfigLoader(registry).load(tmp_path / "cells" / "action_cube.yaml", "cell")
    views = capture_product(cell, tmp_path / "objects" / "biscuit_box.yaml")
    assert (
        [v.grasp for v in views] == ["front"]
        and views[0].image.is_file()
        and views[0].depth.is_file()
    )
    loader = ConfigLoader(registry)
    loaded = loader.load_task(task)
    assert loader.issues == [] and "biscuit_box" in loaded.products
    result = run_task(loaded, runs=tmp_path / "runs", registry=registry)
    outcome = result.outcomes[0]
    assert result.success, outcome.line()
    placement = outcome.metrics["stages"]["release"]["placement"]
    assert placement["target"] == "left_shelf/top/center" and placement["in_target"]
    assert result.report.is_file()
