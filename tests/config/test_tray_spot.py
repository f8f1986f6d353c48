"""A job may place onto a spot of a tray's or desk's top (`place.at`); a shelf's facing is its
spot, and two jobs may not claim the same spot."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from runner.config import ConfigError, ConfigLoader
from runner.config.product_box import T_world_target
from runner.registry import SkillRegistry

REPO = Path(__file__).resolve().parents[2]


def project(tmp_path: Path, edit=lambda text: text) -> Path:
    """A copy of the shipped cells, objects and tasks with remove_expired.yaml edited."""
    for folder in ("cells", "objects", "tasks"):
        shutil.copytree(REPO / folder, tmp_path / folder)
    task = tmp_path / "tasks" / "remove_expired.yaml"
    task.write_text(edit(task.read_text()))
    return task


def load(task: Path):
    return ConfigLoader(SkillRegistry.default()).load_task(task)


def test_each_job_stands_its_product_on_its_own_spot_of_the_tray(tmp_path):
    loaded = load(project(tmp_path))
    tray = loaded.cell.fixture("pick_tray").T_world_top()
    for job in loaded.task.jobs:
        T = T_world_target(loaded.cell, job.place, loaded.products[job.product])
        spot = np.asarray(job.place.at.xyz)
        assert np.allclose(T[:2, 3], tray[:2, 3] + spot[:2]), job.name
        assert 0 <= T[2, 3] - tray[2, 3] < 0.02  # just above the top (the place hover)


def test_two_jobs_on_one_spot_are_refused_at_the_second(tmp_path):
    task = project(tmp_path, lambda t: t.replace("[-0.06, 0.10, 0]", "[0.07, 0.10, 0]"))
    with pytest.raises(ConfigError) as caught:
        load(task)
    [issue] = caught.value.issues
    assert issue.field == "jobs[3].place" and "already claimed by job 'pb_off_left_top'" in (
        issue.message
    )


def test_a_spot_on_a_shelf_is_refused_at_its_at_field(tmp_path):
    def onto_shelf(text: str) -> str:
        return text.replace(
            "place: {fixture: pick_tray, at: {xyz: [0.07, -0.10, 0]",
            "place: {fixture: right_shelf, layer: top, facing: right, at: {xyz: [0.07, -0.10, 0]",
        )

    task = project(tmp_path, onto_shelf)
    with pytest.raises(ConfigError) as caught:
        load(task)
    [issue] = caught.value.issues
    assert issue.field == "jobs[0].place.at" and issue.rule == "ref.spot_on_shelf"
    lines = task.read_text().splitlines()
    assert "facing: right, at:" in lines[issue.line - 1]
