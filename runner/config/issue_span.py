"""Where the text an issue points at ends: the token written at its line and column.

CI annotations and editors underline a span, not a point. An issue is located at the first
character of a YAML key or value, or of a URDF tag; the span runs to the end of that token on
the same line: a quoted scalar to its closing quote, a flow collection to its closing
bracket, a tag to its `>` or first blank, a plain
scalar to the `: `, `,`, `]`, `}` or ` #` that ends it.
"""

from __future__ import annotations

import re
from pathlib import Path

from runner.config.yaml_position import Position

_QUOTED = re.compile(r"""'(?:[^']|'')*'|"(?:[^"\\]|\\.)*\"""")
_TAG = re.compile(r"</?[^\s>]*>?")
_PLAIN = re.compile(r"(?:[^\s:,\]}#]|:(?=\S)|\S#|[ \t]+(?=[^\s#]))+")


def _flow(rest: str) -> str:
    """The flow collection (`[…]` or `{…}`) `rest` starts with, to its closing bracket or the
    line's end."""
    depth = 0
    for i, char in enumerate(rest):
        depth += {"[": 1, "{": 1, "]": -1, "}": -1}.get(char, 0)
        if depth == 0:
            return rest[: i + 1]
    return rest.rstrip()


def _token(rest: str) -> str:
    """The token `rest` starts with (empty when it starts with a blank or nothing)."""
    if rest[:1] in ("[", "{"):
        return _flow(rest)
    if rest.startswith("- ") or rest.rstrip() == "-":
        return "-"  # a block sequence's item
    for pattern in (_QUOTED, _TAG, _PLAIN):
        found = pattern.match(rest)
        if found and found.group():
            return found.group().rstrip()
    return ""


def span_end(line_text: str, at: Position) -> Position:
    """The position of the last character of the token at `at` on `line_text` (`at` itself when
    there is none)."""
    token = _token(line_text[at.col - 1 :]) if 0 < at.col <= len(line_text) else ""
    return Position(at.line, at.col + max(len(token), 1) - 1)


def file_lines(path: Path) -> list[str]:
    """The lines of `path` as text (undecodable bytes replaced); [] when it cannot be read."""
    try:
        return path.read_text(encoding="utf-8", errors="replace").splitlines()
    except OSError:
        return []


def issue_end(lines: list[str], at: Position) -> Position:
    """span_end of `at` in a file of `lines`; `at` itself past the file's end."""
    if not 0 < at.line <= len(lines):
        return at
    return span_end(lines[at.line - 1], at)
