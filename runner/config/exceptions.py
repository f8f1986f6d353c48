"""Errors of the config language: every problem carries its file, line, column and field."""

from __future__ import annotations

from pathlib import Path
from typing import NamedTuple

from runner.exceptions import ShelfbotError


class ConfigIssue(NamedTuple):
    """One problem in one config file; line and column are 1-based.

    `rule` is the problem's stable code, `<area>.<what>` (`yaml.limit.nodes`,
    `schema.extra_field`, `urdf.missing_joint`…): what CI annotations and `--format json` key on.
    """

    file: Path
    line: int
    col: int
    field: str
    message: str
    rule: str = "config.invalid"

    def __str__(self) -> str:
        field = f" {self.field}:" if self.field else ""
        return f"{self.file}:{self.line}:{self.col}:{field} {self.message}"


class ConfigError(ShelfbotError):
    """One or more config files are invalid; `issues` lists every problem found."""

    def __init__(self, issues: list[ConfigIssue]) -> None:
        self.issues = list(issues)
        super().__init__("\n".join(str(i) for i in self.issues))


class YamlLimitError(ConfigError):
    """A YAML file exceeds one of its YamlLimits: `limit` names it, `bound` is its value."""

    def __init__(self, issue: ConfigIssue, limit: str, bound: int) -> None:
        self.limit = limit
        self.bound = bound
        super().__init__([issue])
