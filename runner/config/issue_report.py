"""Formatting config issues for people (text), machines (json) and CI annotations (github)."""

from __future__ import annotations

import os
from pathlib import Path

from runner import strict_json
from runner.config.exceptions import ConfigIssue

FORMATS = ("text", "json", "github")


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


def _github(issue: ConfigIssue) -> str:
    message = f"{issue.field}: {issue.message}" if issue.field else issue.message
    message = message.replace("%", "%25").replace("\r", "%0D").replace("\n", "%0A")
    return f"::error file={display_path(issue.file)},line={issue.line},col={issue.col}::{message}"


def format_issues(issues: list[ConfigIssue], fmt: str, checked: list[Path]) -> str:
    """All issues in one of FORMATS; an empty list gives a one-line all-clear (text) or []."""
    if fmt == "json":
        rows = [dict(issue._replace(file=display_path(issue.file))._asdict()) for issue in issues]
        return strict_json.dumps(
            {"files": [display_path(p) for p in checked], "errors": rows}, indent=2
        )
    if fmt == "github":
        return "\n".join(_github(i) for i in issues)
    if not issues:
        return f"ok: {len(checked)} file(s) valid"
    files = len({i.file for i in issues})
    return "\n".join([*(_text(i) for i in issues), f"{len(issues)} error(s) in {files} file(s)"])
