"""The command line: thin commands, honest exit codes."""

from __future__ import annotations

import json
from pathlib import Path

from typer.testing import CliRunner

from runner.cli import EXIT_INVALID, app

REPO = Path(__file__).resolve().parents[1]
runner = CliRunner()


def test_skills_lists_every_builtin_with_its_parameters():
    result = runner.invoke(app, ["skills"])
    assert result.exit_code == 0
    assert "visual_servo" in result.output and "tolerance: float = 0.001" in result.output
    assert "request: R1|R2|R3|R4|R5 = 'required'" in result.output


def test_objects_show_prints_the_product_as_loaded():
    result = runner.invoke(app, ["objects", "show", "P_A", "--library", str(REPO / "objects")])
    assert result.exit_code == 0
    shown = json.loads(result.output.split("\n", 1)[1])
    assert shown["mu"] == 0.68 and shown["grasps"][0]["name"] == "top"


def test_objects_show_unknown_product_lists_the_valid_ones():
    result = runner.invoke(app, ["objects", "show", "P_Z", "--library", str(REPO / "objects")])
    assert result.exit_code == EXIT_INVALID
    assert "unknown product 'P_Z'; products: P_A, P_B" in result.output


def test_validate_a_missing_path_is_a_user_error_not_a_crash():
    result = runner.invoke(app, ["validate", "no/such/file.yaml"])
    assert result.exit_code == EXIT_INVALID and "no such file or folder" in result.output


def test_validate_unknown_format_is_refused():
    result = runner.invoke(app, ["validate", "--format", "xml", str(REPO / "tasks")])
    assert result.exit_code == EXIT_INVALID and "one of: text, json, github" in result.output


def test_run_on_a_broken_task_exits_2_with_located_errors():
    bad = REPO / "tests" / "config" / "project" / "bad" / "bad_refs.yaml"
    result = runner.invoke(app, ["run", str(bad)])
    assert result.exit_code == EXIT_INVALID
    assert "bad_refs.yaml:12:14: jobs[0].product: unknown product 'cereal'" in result.output


def _project_copy(tmp_path: Path) -> Path:
    import shutil

    for folder in ("objects", "cells"):
        shutil.copytree(REPO / folder, tmp_path / folder)
    return tmp_path


def test_objects_capture_renders_every_pregrasp_view_of_a_product(tmp_path, monkeypatch):
    project = _project_copy(tmp_path)
    for stale in (project / "objects" / "images" / "tea_box").iterdir():
        stale.unlink()
    monkeypatch.chdir(project)
    result = runner.invoke(app, ["objects", "capture", "tea_box"])
    assert result.exit_code == 0, result.output
    assert {p.name for p in (project / "objects" / "images" / "tea_box").iterdir()} == {
        "top.png", "top.depth.png", "front.png", "front.depth.png"}
    assert runner.invoke(app, ["validate", "objects/tea_box.yaml"]).exit_code == 0


def test_calibrate_shows_the_change_and_writes_only_when_told(tmp_path, monkeypatch):
    project = _project_copy(tmp_path)
    monkeypatch.chdir(project)
    before = (project / "objects" / "P_B.yaml").read_text()
    declined = runner.invoke(app, ["calibrate", "P_B"], input="n\n")
    assert "-mu: 0.82" in declined.output and (project / "objects" / "P_B.yaml").read_text() == before
    accepted = runner.invoke(app, ["calibrate", "P_B", "--yes"])
    assert accepted.exit_code == 0, accepted.output
    after = (project / "objects" / "P_B.yaml").read_text()
    assert "mu: 0.82 " not in after and "# what the controller believes" in after
