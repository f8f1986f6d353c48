"""Every broken file of the corpus gives its located messages and exit code 2, never a traceback."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from runner.cli import app
from runner.config.issue_report import display_path

BAD = Path(__file__).parent / "project" / "bad"
CASES = sorted(BAD.glob("*.yaml"))


def expectations(path: Path) -> list[str]:
    """The `# expect: line:col: field: message` lines at the top of a corpus file."""
    lines = path.read_text(errors="replace").splitlines()  # not_utf8.yaml is not UTF-8 on purpose
    return [line.removeprefix("# expect: ") for line in lines if line.startswith("# expect: ")]


def other_file_expectations(path: Path) -> list[str]:
    """The `# expect-file: other/file:line:col: message` lines (a file the corpus file references,
    relative to it), as the report shows them."""
    found = []
    for line in path.read_text(errors="replace").splitlines():
        if line.startswith("# expect-file: "):
            other, rest = line.removeprefix("# expect-file: ").split(":", 1)
            found.append(f"{display_path(path.parent / other)}:{rest}")
    return found


def test_corpus_covers_every_kind_of_mistake():
    names = {p.stem for p in CASES}
    assert {
        "wrong_type",
        "unknown_key",
        "missing_field",
        "bad_pose",
        "bad_refs",
        "unknown_skill",
        "unknown_skill_param",
        "syntax_error",
        "escapes_root",
        "duplicate_names",
        "urdf_missing",
        "image_missing",
        "missing_file",
        "renamed_joints",
        "missing_parent",
        "missing_frames",
        "home_limits",
        "urdf_syntax",
        "grasp_above",
        "grasp_too_wide",
        "grasp_off_face",
        "too_heavy",
        "facing_stocked",
        "facing_claimed_twice",
        "inside_fixture",
        "alias_bomb",
        "large_file",
        "deep_nesting",
        "self_reference",
        "control_character",
        "not_utf8",
    } <= names
    assert all(expectations(p) for p in CASES), "every corpus file states what it expects"


@pytest.mark.parametrize("path", CASES, ids=[p.stem for p in CASES])
def test_broken_file_reports_located_errors_and_exits_2(path: Path):
    result = CliRunner().invoke(app, ["validate", str(path)])
    assert result.exit_code == 2, result.output
    shown = display_path(path)
    reported = [line for line in result.output.splitlines() if line.startswith(shown)]
    for expected in expectations(path):
        assert any(line.startswith(f"{shown}:{expected}") for line in reported), (
            f"missing {expected!r} in:\n{result.output}"
        )
    assert len(reported) == len(expectations(path)), result.output
    for expected in other_file_expectations(path):
        assert any(line.startswith(expected) for line in result.output.splitlines()), (
            f"missing {expected!r} in:\n{result.output}"
        )
    assert "Traceback" not in result.output


def test_a_real_process_exits_2_without_traceback_on_a_broken_file():
    path = BAD / "syntax_error.yaml"
    proc = subprocess.run(
        [sys.executable, "-m", "runner", "validate", str(path)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 2
    assert f"{display_path(path)}:6:4: YAML error" in proc.stderr
    assert "Traceback" not in proc.stderr + proc.stdout


def test_json_format_lists_every_error_with_its_position():
    import json

    path = BAD / "bad_refs.yaml"
    result = CliRunner().invoke(app, ["validate", "--format", "json", str(path)])
    rows = json.loads(result.output)["issues"]
    assert result.exit_code == 2
    assert [(r["line"], r["col"], r["field"]) for r in rows][:2] == [
        (12, 14, "jobs[0].product"),
        (18, 22, "jobs[1].place.fixture"),
    ]
