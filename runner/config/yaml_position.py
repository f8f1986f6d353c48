"""Where something is written in a YAML file: its line and column, and its data path."""

from __future__ import annotations

import re
from typing import NamedTuple

import yaml

DataPath = tuple[str | int, ...]

# The line breaks PyYAML counts, so a position found in the text agrees with the parser's marks.
_LINE_BREAK = re.compile("\r\n|[\n\r\x85\u2028\u2029]")


class Position(NamedTuple):
    """1-based line and column in a file."""

    line: int
    col: int


def mark_position(mark: yaml.Mark) -> Position:
    """The position of a PyYAML mark (0-based) as 1-based line and column."""
    return Position(mark.line + 1, mark.column + 1)


def text_position(text: str, index: int) -> Position:
    """The position of the character `index` of `text`."""
    breaks = list(_LINE_BREAK.finditer(text, 0, index))
    line_start = breaks[-1].end() if breaks else 0
    return Position(len(breaks) + 1, index - line_start + 1)


def format_path(path: DataPath) -> str:
    """('jobs', 0, 'place') -> 'jobs[0].place'."""
    out = ""
    for part in path:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out
