"""Reading YAML safely while keeping where every key and value came from."""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any, NamedTuple

import yaml

from runner.config.exceptions import ConfigError, ConfigIssue

DataPath = tuple[str | int, ...]


class Position(NamedTuple):
    """1-based line and column in a file."""

    line: int
    col: int


class _Loader(yaml.SafeLoader):
    """The safe loader, reading floats as YAML 1.2 does (`2e5` is a number, not a string)."""


_FLOAT_1_2 = re.compile(r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
    |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
    |\.[0-9_]+(?:[eE][-+]?[0-9]+)?
    |[-+]?\.(?:inf|Inf|INF)
    |\.(?:nan|NaN|NAN))$""", re.X)
_Loader.add_implicit_resolver("tag:yaml.org,2002:float", _FLOAT_1_2, list("-+0123456789."))


def _position(node: yaml.Node) -> Position:
    return Position(node.start_mark.line + 1, node.start_mark.column + 1)


class YamlSource(NamedTuple):
    """A parsed YAML file: its data, the position of every value and key, and its duplicate keys."""

    path: Path
    data: Any
    values: dict[DataPath, Position]
    keys: dict[DataPath, Position]
    duplicates: list[ConfigIssue]

    def position(self, path: DataPath, *, key: bool = False) -> Position:
        """Where `path` is written (its key when `key`), else its closest written ancestor."""
        table = self.keys if key else self.values
        for n in range(len(path), -1, -1):
            hit = table.get(path[:n]) or self.values.get(path[:n])
            if hit:
                return hit
        return Position(1, 1)

    def issue(self, path: DataPath, message: str, *, key: bool = False) -> ConfigIssue:
        """A ConfigIssue located at `path`."""
        line, col = self.position(path, key=key)
        return ConfigIssue(self.path, line, col, format_path(path), message)


def format_path(path: DataPath) -> str:
    """('jobs', 0, 'place') -> 'jobs[0].place'."""
    out = ""
    for part in path:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out


def _walk(node: yaml.Node, path: DataPath, src: YamlSource, issues: list[ConfigIssue]) -> None:
    src.values[path] = _position(node)
    if isinstance(node, yaml.MappingNode):
        seen: set[str] = set()
        for key_node, value_node in node.value:
            key = key_node.value
            if key in seen:
                line, col = _position(key_node)
                issues.append(ConfigIssue(src.path, line, col, format_path(path + (key,)),
                                          f"duplicate key {key!r}"))
            seen.add(key)
            src.keys[path + (key,)] = _position(key_node)
            _walk(value_node, path + (key,), src, issues)
    elif isinstance(node, yaml.SequenceNode):
        for i, item in enumerate(node.value):
            _walk(item, path + (i,), src, issues)


def _read_text(path: Path) -> str:
    try:
        return path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise ConfigError([ConfigIssue(path, 1, 1, "", f"cannot read file: {exc}")]) from exc


def read_yaml(path: Path) -> YamlSource:
    """Parse `path` with the safe loader; syntax errors and tags raise ConfigError, duplicate keys are kept."""
    loader = _Loader(_read_text(path))
    try:
        node = loader.get_single_node()
        data = loader.construct_document(node) if node is not None else None
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line, col = (mark.line + 1, mark.column + 1) if mark else (1, 1)
        raise ConfigError([ConfigIssue(path, line, col, "", f"YAML error: {exc.problem or exc}")]) from exc
    except yaml.YAMLError as exc:
        raise ConfigError([ConfigIssue(path, 1, 1, "", f"YAML error: {exc}")]) from exc
    finally:
        loader.dispose()
    src = YamlSource(path, data, {}, {}, [])
    if node is not None:
        _walk(node, (), src, src.duplicates)
    return src
