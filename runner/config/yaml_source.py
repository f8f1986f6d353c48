"""Reading YAML safely while keeping where every key and value came from."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, NamedTuple

import yaml

from runner.config.exceptions import ConfigError, ConfigIssue
from runner.config.yaml_limits import YamlLimits
from runner.config.yaml_loader import YamlLoader
from runner.config.yaml_position import DataPath, Position, format_path, mark_position
from runner.config.yaml_text import read_text

__all__ = ["DataPath", "Position", "YamlSource", "format_path", "read_yaml"]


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

    def issue(
        self, path: DataPath, message: str, *, key: bool = False, rule: str = "config.invalid"
    ) -> ConfigIssue:
        """A ConfigIssue of code `rule` located at `path`."""
        line, col = self.position(path, key=key)
        return ConfigIssue(self.path, line, col, format_path(path), message, rule)

    def path_at(self, position: Position) -> DataPath:
        """The deepest data path whose value or key is written at `position`; () if none."""
        # A block mapping starts where its first key does: the key is the likelier subject.
        written = [
            p for table in (self.values, self.keys) for p, at in table.items() if at == position
        ]
        return max(written, key=len, default=())


_Child = tuple[int, str | int, yaml.Node]  # slot in its collection, data-path part, node


class _Written(NamedTuple):
    """Where a value is written, and the data path it is reached by."""

    position: Position
    path: DataPath


@dataclass
class _Walk:
    """One pass over a composed document, aliases expanded: positions, duplicate keys, limits.

    It runs before construction, so that an alias bomb or a self-reference is stopped here
    instead of inside PyYAML's constructor or its recursive merge-key flattening.
    """

    src: YamlSource
    loader: YamlLoader
    nodes: int = 1
    ancestors: set[int] = field(default_factory=set)

    def visit(self, node: yaml.Node, path: DataPath, via: _Written | None) -> None:
        """Record `node`'s children at `path`; `via` is the outermost alias above it, if any.

        A limit crossed inside an alias' expansion is reported at that alias: the nodes it
        expands to are each fine where they are written.
        """
        self.ancestors.add(id(node))
        for i, part, child in self._children(node, path):
            use = self.loader.aliases.get((id(node), i))
            here = _Written(
                Position(use.line, use.col) if use else mark_position(child.start_mark),
                path + (part,),
            )
            if id(child) in self.ancestors:
                raise self._self_reference(here, use.anchor if use else "")
            self._count(len(here.path), via or here, 2 if isinstance(node, yaml.MappingNode) else 1)
            self.src.values[here.path] = here.position
            self.visit(child, here.path, via or (here if use else None))
        self.ancestors.discard(id(node))

    def _children(self, node: yaml.Node, path: DataPath) -> Iterator[_Child]:
        """(slot, path part, child) of every item or value of `node`; duplicate keys are noted."""
        if isinstance(node, yaml.SequenceNode):
            yield from ((i, i, item) for i, item in enumerate(node.value))
        if not isinstance(node, yaml.MappingNode):
            return
        seen: set[str] = set()
        for i, (key_node, value_node) in enumerate(node.value):
            if not isinstance(key_node, yaml.ScalarNode):
                continue  # the constructor rejects it: a list or mapping cannot be a key
            yield i, self._key(key_node, path, seen), value_node

    def _key(self, key_node: yaml.ScalarNode, path: DataPath, seen: set[str]) -> str:
        """Record where the key under `path` is written, noting it if `seen` already."""
        key, at = key_node.value, mark_position(key_node.start_mark)
        if key in seen:
            issue = ConfigIssue(
                self.src.path,
                *at,
                format_path(path + (key,)),
                f"duplicate key {key!r}",
                "yaml.duplicate_key",
            )
            self.src.duplicates.append(issue)
        seen.add(key)
        self.src.keys[path + (key,)] = at
        return key

    def _count(self, depth: int, at: _Written, nodes: int) -> None:
        """Count `nodes` more (a value and its key, or an item) at `depth` [levels]."""
        limits = self.loader.limits
        self.nodes += nodes
        if depth > limits.max_depth:
            raise limits.too_deep(self.src.path, at.position, format_path(at.path))
        if self.nodes > limits.max_nodes:
            raise limits.too_many_nodes(self.src.path, at.position, format_path(at.path))

    def _self_reference(self, at: _Written, anchor: str) -> ConfigError:
        message = f"alias *{anchor} refers to a collection that contains it (a self-reference)"
        (line, col), field_path = at.position, format_path(at.path)
        issue = ConfigIssue(self.src.path, line, col, field_path, message, "yaml.self_reference")
        return ConfigError([issue])


def read_yaml(path: Path, limits: YamlLimits = YamlLimits()) -> YamlSource:
    """Parse `path` with the safe loader within `limits`; syntax errors, tags and limits raise
    ConfigError, duplicate keys are kept."""
    loader = YamlLoader(read_text(path, limits), path, limits)
    src = YamlSource(path, None, {}, {}, [])
    try:
        node = loader.get_single_node()
        if node is not None:
            src.values[()] = mark_position(node.start_mark)
            _Walk(src, loader).visit(node, (), None)
        return src._replace(data=loader.construct_document(node) if node is not None else None)
    except yaml.MarkedYAMLError as exc:
        raise _yaml_error(src, exc) from exc
    except yaml.YAMLError as exc:
        raise ConfigError(
            [ConfigIssue(path, 1, 1, "", f"YAML error: {exc}", "yaml.syntax")]
        ) from exc
    finally:
        loader.dispose()


def _yaml_error(src: YamlSource, exc: yaml.MarkedYAMLError) -> ConfigError:
    mark = exc.problem_mark or exc.context_mark
    line, col = mark_position(mark) if mark else (1, 1)
    field_path = format_path(src.path_at(Position(line, col)))
    message = f"YAML error: {exc.problem or exc}"
    return ConfigError([ConfigIssue(src.path, line, col, field_path, message, "yaml.syntax")])
