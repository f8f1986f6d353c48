"""The shipped files and a small test project load into the models later code runs on."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import jsonschema
import numpy as np
import pytest
from typer.testing import CliRunner

from runner.cli import app
from runner.config import ConfigError, ConfigLoader, Shelf
from runner.config.loader import find_root
from runner.config.yaml_source import read_yaml
from runner.registry import SkillRegistry

REPO = Path(__file__).resolve().parents[2]
PROJECT = Path(__file__).parent / "project"


def load(task: Path):
    return ConfigLoader(SkillRegistry.default()).load_task(task)


def test_shipped_refill_task_loads_with_everything_it_references():
    loaded = load(REPO / "tasks" / "refill.yaml")
    assert loaded.root == REPO
    assert {"P_A", "P_B"} <= set(loaded.products) and len(loaded.products) >= 5
    assert loaded.cell.robot.urdf.is_file() and loaded.cell.robot.urdf.is_absolute()
    assert [s.skill for s in loaded.pipeline.stages][:2] == ["planned_move", "visual_servo"]


def test_thesis_products_carry_table_4_6_friction():
    loaded = load(REPO / "tasks" / "refill.yaml")
    assert (loaded.products["P_A"].mu, loaded.products["P_A"].beta_A) == (0.68, 2.5e5)
    assert (loaded.products["P_B"].mu, loaded.products["P_B"].beta_A) == (0.82, 4.4e5)


def test_good_project_loads_and_resolves_references_relative_to_each_file():
    loaded = load(PROJECT / "tasks" / "task.yaml")
    image = loaded.products["box"].grasps[0].pregrasp.image
    assert image == (PROJECT / "objects" / "images" / "top.png").resolve()
    assert loaded.pipeline.stages[1].params == {"gain": 0.5}


def test_errors_of_several_files_are_reported_together(tmp_path: Path):
    shutil.copytree(PROJECT, tmp_path / "p", ignore=shutil.ignore_patterns("bad"))
    cell = tmp_path / "p" / "cells" / "cell.yaml"
    cell.write_text(cell.read_text().replace("size: [0.3, 0.4, 0.04]", "size: [0.3, 0.4]"))
    obj = tmp_path / "p" / "objects" / "box.yaml"
    obj.write_text(obj.read_text().replace("mu: 0.7", "mu: 0"))
    with pytest.raises(ConfigError) as err:
        load(tmp_path / "p" / "tasks" / "task.yaml")
    files = {i.file.name for i in err.value.issues}
    assert {"cell.yaml", "box.yaml"} <= files


def test_root_is_the_nearest_folder_holding_cells_and_objects(tmp_path: Path):
    assert find_root(REPO / "tasks" / "refill.yaml") == REPO
    assert find_root(PROJECT / "bad" / "bad_refs.yaml") == PROJECT
    assert find_root(REPO / "examples" / "tasks" / "sensitivity" / "pa_mu_under.yaml") == REPO
    (tmp_path / "tasks").mkdir()
    assert find_root(tmp_path / "tasks" / "t.yaml") == tmp_path  # fallback: any one of the folders


def test_schema_rejects_an_unknown_key(tmp_path: Path):
    CliRunner().invoke(app, ["schema", "--out", str(tmp_path)])
    schema = json.loads((tmp_path / "object.schema.json").read_text())
    data = read_yaml(REPO / "objects" / "P_A.yaml").data
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate({**data, "frction": 1}, schema)


def test_a_product_added_as_one_yaml_file_is_listed_and_validates(tmp_path: Path):
    project = tmp_path / "shop"
    shutil.copytree(REPO / "objects", project / "objects")
    text = (
        (REPO / "objects" / "tea_box.yaml")
        .read_text()
        .replace("name: tea_box", "name: coffee_pods")
    )
    (project / "objects" / "coffee_pods.yaml").write_text(
        text.replace("textures/tea_box", "textures/tea_box")
    )
    runner = CliRunner()
    listed = runner.invoke(app, ["objects", "list", "--library", str(project / "objects")])
    assert listed.exit_code == 0 and "coffee_pods" in listed.output
    checked = runner.invoke(app, ["validate", str(project / "objects" / "coffee_pods.yaml")])
    assert checked.exit_code == 0, checked.output


def test_shelf_slots_sit_on_their_board_and_spread_across_the_width():
    loaded = load(REPO / "tasks" / "refill.yaml")
    shelf = loaded.cell.fixture("right_shelf")
    assert isinstance(shelf, Shelf)
    slots = [shelf.T_world_slot("middle", f) for f in ("left", "center", "right")]
    heights = {round(T[2, 3], 6) for T in slots}
    assert heights == {0.33}
    spacing = np.diff([T[:3, 3] for T in slots], axis=0)
    assert np.allclose(spacing[0], spacing[1]) and np.linalg.norm(spacing[0]) > 0.1
    assert shelf.clearance("bottom") == pytest.approx(0.33 - 0.02 - 0.10)


def test_shelf_boards_are_collision_boxes_under_each_layer():
    shelf = load(REPO / "tasks" / "refill.yaml").cell.fixture("right_shelf")
    boxes = {b.name: b for b in shelf.collision_boxes()}
    board = boxes["right_shelf/middle"]
    assert board.T_world_box[2, 3] + board.size[2] / 2 == pytest.approx(0.33)
    assert {"right_shelf/back", "right_shelf/side_neg", "right_shelf/side_pos"} <= set(boxes)
