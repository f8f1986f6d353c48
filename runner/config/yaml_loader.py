"""The safe YAML loader shelfbot reads with: YAML 1.2 floats, composition bounded by YamlLimits."""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any, NamedTuple

import yaml

from runner.config.yaml_limits import YamlLimits
from runner.config.yaml_position import format_path, mark_position

Slot = tuple[int, int]  # (id of a collection node, index of one of its items or key-value pairs)


class AliasUse(NamedTuple):
    """An alias as written: the anchor it names and its 1-based line and column."""

    anchor: str
    line: int
    col: int


class YamlLoader(yaml.SafeLoader):
    """The safe loader, reading floats as YAML 1.2 does (`2e5` is a number, not a string).

    Composing stops at the limits' depth and node count, before PyYAML's recursive composer
    can overflow; every alias is recorded at the slot it fills, since PyYAML's composer hands
    out the anchored node itself and so forgets where the alias was written.
    """

    def __init__(self, text: str, file: Path, limits: YamlLimits) -> None:
        super().__init__(text)
        self.file = file
        self.limits = limits
        self.aliases: dict[Slot, AliasUse] = {}
        self._path: list[str | int | None] = []  # of the node being composed; None: a complex key
        self._composed = 0

    def compose_node(self, parent: yaml.Node | None, index: Any) -> yaml.Node:
        event = self.peek_event()
        self._composed += 1
        if parent is None:
            return super().compose_node(parent, index)
        self._path.append(_path_part(index, event))
        try:
            self._check(parent, index, event)
            return super().compose_node(parent, index)
        finally:
            self._path.pop()

    def _check(self, parent: yaml.Node, index: Any, event: yaml.Event) -> None:
        at = mark_position(event.start_mark)
        if len(self._path) > self.limits.max_depth:
            raise self.limits.too_deep(self.file, at, self._field())
        if self._composed > self.limits.max_nodes:
            raise self.limits.too_many_nodes(self.file, at, self._field())
        if isinstance(event, yaml.AliasEvent) and index is not None:
            self.aliases[(id(parent), len(parent.value))] = AliasUse(event.anchor, *at)

    def _field(self) -> str:
        return format_path(tuple(p for p in self._path if p is not None))

    def construct_object(self, node: yaml.Node, deep: bool = False) -> Any:
        try:
            return super().construct_object(node, deep)
        except (ValueError, OverflowError) as exc:
            # Python rejects some well-formed scalars (2024-13-45, a 5000-digit int): locate them.
            # Only the reason before any ';' is kept: the rest is advice to Python programmers.
            reason = str(exc).split(";")[0]
            kind = node.tag.rsplit(":", 1)[-1]
            message = f"cannot read {_excerpt(node)} as {kind}: {reason}"
            raise yaml.constructor.ConstructorError(None, None, message, node.start_mark) from exc


def _path_part(index: Any, event: yaml.Event) -> str | int | None:
    """The data-path part of the node composed from `event`, given compose_node's `index`."""
    if isinstance(index, yaml.ScalarNode):
        return index.value  # a value, under this key
    if isinstance(index, int):
        return index  # an item
    return event.value if isinstance(event, yaml.ScalarEvent) else None  # a key: itself


def _excerpt(node: yaml.Node) -> str:
    text = str(node.value)
    return repr(text if len(text) <= 24 else text[:24] + "…")


_FLOAT_1_2 = re.compile(
    r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
    |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
    |\.[0-9_]+(?:[eE][-+]?[0-9]+)?
    |[-+]?\.(?:inf|Inf|INF)
    |\.(?:nan|NaN|NAN))$""",
    re.X,
)
YamlLoader.add_implicit_resolver("tag:yaml.org,2002:float", _FLOAT_1_2, list("-+0123456789."))
