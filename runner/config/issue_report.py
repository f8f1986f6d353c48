"""Formatting config issues for people (text), machines (json) and CI annotations (github).

`text` shows paths relative to the working directory; `json` and `github` relative to the
repository root (runner.config.repository_root), which is what CI resolves them against.
"""

from __future__ import annotations

import os
from pathlib import Path

from runner import strict_json
from runner.config.exceptions import ConfigIssue
from runner.config.github_annotation import workflow_command
from runner.config.issue_span import file_lines, issue_end
from runner.config.repository_root import relative_to_root, repository_root
from runner.config.yaml_position import Position

FORMATS = ("text", "json", "github")
JSON_FORMAT_VERSION = 1  # bumped on any change a reader of `--format json` would notice
SEVERITY = "error"  # every config issue stops the run; none is a warning yet


def display_path(path: Path) -> str:
    """`path` relative to the working directory when it lies below it."""
    try:
        return (
            os.path.relpath(path) if Path(path).resolve().is_relative_to(Path.cwd()) else str(path)
        )
    except ValueError:
        return str(path)


def _text(issue: ConfigIssue) -> str:
    return str(issue._replace(file=display_path(issue.file)))


def _ends(issues: list[ConfigIssue]) -> list[Position]:
    """Where the token each issue points at ends (each file read once)."""
    lines = {file: file_lines(file) for file in {i.file for i in issues}}
    return [issue_end(lines[i.file], Position(i.line, i.col)) for i in issues]


def _github(issue: ConfigIssue, end: Position, root: Path) -> str:
    message = f"{issue.field}: {issue.message}" if issue.field else issue.message
    properties = {
        "file": relative_to_root(issue.file, root),
        "line": issue.line,
        "col": issue.col,
        "endLine": end.line,
        "endColumn": end.col,
        "title": f"shelfbot {issue.rule}" + (f" at {issue.field}" if issue.field else ""),
    }
    return workflow_command(SEVERITY, properties, message)


def _json_row(issue: ConfigIssue, end: Position, root: Path) -> dict[str, str | int]:
    return {
        "file": relative_to_root(issue.file, root),
        "line": issue.line,
        "col": issue.col,
        "end_line": end.line,
        "end_col": end.col,
        "field": issue.field,
        "message": issue.message,
        "severity": SEVERITY,
        "rule": issue.rule,
    }


def _json(issues: list[ConfigIssue], checked: list[Path], root: Path) -> str:
    rows = [_json_row(i, end, root) for i, end in zip(issues, _ends(issues), strict=True)]
    document = {
        "format_version": JSON_FORMAT_VERSION,
        "root": root.as_posix(),
        "files": [relative_to_root(p, root) for p in checked],
        "issues": rows,
    }
    return strict_json.dumps(document, indent=2)


def format_issues(issues: list[ConfigIssue], fmt: str, checked: list[Path]) -> str:
    """All issues in one of FORMATS; an empty list gives a one-line all-clear (text) or no issues.

    The repository root of json and github is that of the first file checked (or issue).
    """
    root = repository_root(next(iter([*checked, *(i.file for i in issues)]), Path.cwd()))
    if fmt == "json":
        return _json(issues, checked, root)
    if fmt == "github":
        ends = _ends(issues)
        return "\n".join(_github(i, end, root) for i, end in zip(issues, ends, strict=True))
    if not issues:
        return f"ok: {len(checked)} file(s) valid"
    files = len({i.file for i in issues})
    return "\n".join([*(_text(i) for i in issues), f"{len(issues)} error(s) in {files} file(s)"])
