"""Writing calibrated μ and β_A back into a product YAML: only those two scalars change, comments stay."""

from __future__ import annotations

import difflib
import re
from pathlib import Path
from typing import NamedTuple

from runner.api import ShelfbotError
from runner.api.config import YamlSource, read_yaml

# A plain YAML scalar token: runs to the first space, comma, closing bracket or comment.
_TOKEN = re.compile(r"[^\s,#\]}]+")
KEYS = ("mu", "beta_A")  # the controller's beliefs at the top level, never the `sim:` truth


class FrictionYamlError(ShelfbotError):
    """The product YAML has no plain top-level scalar where μ or β_A should be rewritten."""

    def __init__(self, path: Path, key: str, message: str) -> None:
        super().__init__(f"{path}: {key}: {message}")
        self.path, self.key = path, key


class FrictionRewrite(NamedTuple):
    """A product file before and after: path, old text, new text."""

    path: Path
    old: str
    new: str

    def diff(self) -> str:
        """Unified diff old → new, for showing before writing."""
        name = str(self.path)
        return "".join(
            difflib.unified_diff(
                self.old.splitlines(keepends=True),
                self.new.splitlines(keepends=True),
                fromfile=name,
                tofile=f"{name} (calibrated)",
            )
        )

    def write(self) -> None:
        """Replace the file with the new text."""
        self.path.write_text(self.new, encoding="utf-8")


def format_value(key: str, value: float) -> str:
    """μ with three decimals (0.681), β_A in three significant digits (2.85e+05)."""
    return f"{value:.3f}" if key == "mu" else f"{value:.3g}"


def replace_scalars(text: str, source: YamlSource, values: dict[str, str]) -> str:
    """`text` with the top-level scalars `values` (key → new token) replaced at their YAML positions."""
    lines = text.splitlines(keepends=True)
    for key, token in values.items():
        position = source.values.get((key,))
        if position is None:
            raise FrictionYamlError(source.path, key, "not written at the top level of the file")
        line = lines[position.line - 1]
        start = position.col - 1
        match = _TOKEN.match(line, start)
        if match is None:
            raise FrictionYamlError(source.path, key, f"no plain scalar at line {position.line}")
        lines[position.line - 1] = (
            line[:start]
            + token
            + _keep_comment_column(line[match.end() :], len(token) - len(match.group()))
        )
    return "".join(lines)


def _keep_comment_column(rest: str, growth: int) -> str:
    """The text after a replaced token, its spaces before a comment adjusted by -growth (at least one)."""
    gap = len(rest) - len(rest.lstrip(" "))
    if not rest[gap:].startswith("#"):
        return rest
    return " " * max(1, gap - growth) + rest[gap:]


def rewrite_friction(path: Path, mu: float, beta_A: float) -> FrictionRewrite:
    """The product file at `path` with its top-level `mu:` and `beta_A:` set to the given values [-], [N s/m^3]."""
    source = read_yaml(Path(path))
    old = Path(path).read_text(encoding="utf-8")
    new = replace_scalars(
        old, source, {"mu": format_value("mu", mu), "beta_A": format_value("beta_A", beta_A)}
    )
    return FrictionRewrite(Path(path), old, new)
