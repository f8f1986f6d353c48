"""`validate --format github|json`: annotations per the workflow-command spec, versioned JSON."""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

import pytest
from typer.testing import CliRunner

from runner.cli import EXIT_INVALID, app
from runner.config.github_annotation import escape_data, escape_property, workflow_command
from runner.config.issue_report import JSON_FORMAT_VERSION
from runner.config.issue_span import span_end
from runner.config.yaml_position import Position

REPO = Path(__file__).resolve().parents[2]
ODD_NAMES = ("a,b:c.yaml", "100%.yaml", "x%2C y.yaml")


def _unescape(text: str, table: tuple[tuple[str, str], ...]) -> str:
    for code, raw in table:
        text = text.replace(code, raw)
    return text


_DATA_CODES = (("%0D", "\r"), ("%0A", "\n"), ("%25", "%"))
_PROPERTY_CODES = (("%0D", "\r"), ("%0A", "\n"), ("%3A", ":"), ("%2C", ","), ("%25", "%"))


def parse_command(line: str) -> tuple[str, dict[str, str], str]:
    """A workflow command read the way the Actions runner reads one (ActionCommand.TryParseV2):
    `::name k=v,k=v::message`, properties split at `,` and the first `=`, then unescaped."""
    assert line.startswith("::")
    head, message = line[2:].split("::", 1)
    name, _, props = head.partition(" ")
    properties = {}
    for prop in filter(None, props.split(",")):
        key, value = prop.split("=", 1)
        properties[key] = _unescape(value, _PROPERTY_CODES)
    return name, properties, _unescape(message, _DATA_CODES)


def test_escapes_follow_the_spec():
    assert escape_data("100% done\r\nnext: a,b") == "100%25 done%0D%0Anext: a,b"
    assert escape_property("objects/a,b:c%.yaml\n") == "objects/a%2Cb%3Ac%25.yaml%0A"


@pytest.mark.parametrize("value", ["a,b:c", "%2C", "100%", "line\nbreak\r", "k=v,::x"])
def test_a_command_round_trips_through_the_runners_parser(value):
    line = workflow_command("error", {"file": value, "title": value}, f"msg {value}")
    assert "\n" not in line and "\r" not in line
    assert parse_command(line) == ("error", {"file": value, "title": value}, f"msg {value}")


def _odd_project(tmp_path: Path, git: bool = True) -> Path:
    """A git repository (or a plain folder) of products with odd file names, each a bad `mu`."""
    repo = tmp_path / "repo"
    shutil.copytree(REPO / "cells", repo / "cells")
    shutil.copytree(REPO / "objects" / "images" / "P_B", repo / "objects" / "images" / "P_B")
    shutil.copytree(REPO / "objects" / "textures" / "P_B", repo / "objects" / "textures" / "P_B")
    text = (REPO / "objects" / "P_B.yaml").read_text().replace("mu: 0.82 ", "mu: high ")
    for i, name in enumerate(ODD_NAMES):
        (repo / "objects" / name).write_text(text.replace("name: P_B", f"name: odd_{i}"))
    if git:
        subprocess.run(["git", "init", "-q", str(repo)], check=True)
    (repo / "tools").mkdir()
    return repo


def _line_of(path: Path, text: str) -> int:
    """The 1-based number of the first line of `path` that contains `text`."""
    lines = path.read_text().splitlines()
    return next(n for n, line in enumerate(lines, start=1) if text in line)


def test_github_annotations_of_odd_file_names_parse_back_repository_relative(tmp_path, monkeypatch):
    repo = _odd_project(tmp_path)
    monkeypatch.chdir(repo / "tools")  # not the root: paths must not be relative to here
    result = CliRunner().invoke(app, ["validate", "--format", "github", "../objects"])
    assert result.exit_code == EXIT_INVALID
    commands = [parse_command(line) for line in result.output.splitlines()]
    assert sorted(props["file"] for _, props, _ in commands) == sorted(
        f"objects/{name}" for name in ODD_NAMES
    )
    for name, props, message in commands:
        assert name == "error"
        line = str(_line_of(repo / "objects" / ODD_NAMES[0], "mu: high"))
        assert (props["line"], props["col"], props["endLine"], props["endColumn"]) == (
            line,
            "5",
            line,
            "8",
        )  # `high` on the line `mu: high`
        assert props["title"] == "shelfbot schema.type at mu"
        assert message == "mu: expected a number, got 'high'"


def test_json_is_versioned_with_severity_rule_and_span(tmp_path, monkeypatch):
    repo = _odd_project(tmp_path)
    monkeypatch.chdir(repo / "tools")
    result = CliRunner().invoke(app, ["validate", "--format", "json", "../objects/a,b:c.yaml"])
    document = json.loads(result.output)
    assert result.exit_code == EXIT_INVALID
    assert document["format_version"] == JSON_FORMAT_VERSION
    assert document["files"] == ["objects/a,b:c.yaml"]
    line = _line_of(repo / "objects" / "a,b:c.yaml", "mu: high")
    assert document["issues"] == [
        {
            "file": "objects/a,b:c.yaml",
            "line": line,
            "col": 5,
            "end_line": line,
            "end_col": 8,
            "field": "mu",
            "message": "expected a number, got 'high'",
            "severity": "error",
            "rule": "schema.type",
        }
    ]


def test_outside_a_git_repository_paths_are_relative_to_the_project_root(tmp_path, monkeypatch):
    repo = _odd_project(tmp_path, git=False)
    monkeypatch.chdir(repo / "tools")
    result = CliRunner().invoke(app, ["validate", "--format", "json", "../objects/100%.yaml"])
    document = json.loads(result.output)
    assert document["root"] == repo.resolve().as_posix()  # the folder of cells/ and objects/
    assert [issue["file"] for issue in document["issues"]] == ["objects/100%.yaml"]


def test_json_of_valid_files_has_no_issues():
    result = CliRunner().invoke(app, ["validate", "--format", "json", str(REPO / "tasks")])
    document = json.loads(result.output)
    assert result.exit_code == 0
    assert document["issues"] == [] and "tasks/refill.yaml" in document["files"]


def test_every_issue_of_the_broken_corpus_has_its_own_rule_code():
    bad = REPO / "tests" / "config" / "project" / "bad"
    result = CliRunner().invoke(app, ["validate", "--format", "json", str(bad)])
    rules = {(r["file"].rsplit("/", 1)[-1], r["rule"]) for r in json.loads(result.output)["issues"]}
    assert all(rule != "config.invalid" for _, rule in rules)
    for expected in [
        ("alias_bomb.yaml", "yaml.limit.nodes"),
        ("renamed_joints.yaml", "urdf.missing_joint"),
        ("unknown_key.yaml", "schema.extra_field"),
        ("missing_file.yaml", "file.not_found"),
        ("unknown_fixture_type.yaml", "schema.unknown_tag"),
        ("bad_refs.yaml", "ref.unknown_product"),
        ("missing_parent.urdf", "urdf.missing_link"),
    ]:
        assert expected in rules


@pytest.mark.parametrize(
    "line, col, end",
    [
        ("mu: high   # comment", 5, 8),
        ("size: [0.06, [1, 2]], x", 7, 20),
        ('name: "a: b"  # c', 7, 12),
        ("- name: top", 1, 1),
        ("  <joint name='j' type='fixed'>", 3, 8),
        ("key: a plain scalar, more", 6, 19),
        ("mu:", 4, 4),  # nothing written there: the point itself
    ],
)
def test_a_span_ends_where_the_token_does(line, col, end):
    assert span_end(line, Position(3, col)) == Position(3, end)
