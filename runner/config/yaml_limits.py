"""How much one YAML file may cost to read, so that no file can hang or crash the reader."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from runner.config.exceptions import ConfigIssue, YamlLimitError
from runner.config.yaml_position import Position

# Deeper than this, PyYAML's recursive composer (3 frames a level) meets Python's recursion limit
# (1000 frames; it failed near 350 levels under the CLI): the most --max-yaml-depth accepts.
MAX_DEPTH_CEILING = 200


@dataclass(frozen=True)
class YamlLimits:
    """Bounds on one YAML file: its size [bytes], nesting [levels], nodes with aliases expanded."""

    # The largest shipped file is 3.6 KB holding 224 nodes nested 6 deep: the defaults leave ~300x
    # in size, ~200x in nodes and 10x in depth. PyYAML composes some 40 000 nodes a second in
    # pure Python, so the node bound is also the bound on reading time (about a second); the
    # depth bound keeps its recursive composer (3 frames a level) far from Python's 1000 frames.
    max_bytes: int = 1 << 20
    max_depth: int = 64
    max_nodes: int = 50_000

    def too_large(self, file: Path, size: int) -> YamlLimitError:
        """The error for a file of `size` [bytes] over max_bytes."""
        message = f"file is {size} bytes, over the limit of {self.max_bytes}"
        return self._error("max_bytes", file, Position(1, 1), "", message)

    def too_deep(self, file: Path, at: Position, field: str) -> YamlLimitError:
        """The error for a value nested more than max_depth levels, written `at`."""
        message = f"nested deeper than the limit of {self.max_depth} levels"
        return self._error("max_depth", file, at, field, message)

    def too_many_nodes(self, file: Path, at: Position, field: str) -> YamlLimitError:
        """The error for a file whose node number max_nodes + 1 (aliases expanded) is `at`."""
        message = f"more than the limit of {self.max_nodes} nodes, counting every alias expansion"
        return self._error("max_nodes", file, at, field, message)

    def _error(
        self, limit: str, file: Path, at: Position, field: str, message: str
    ) -> YamlLimitError:
        option = "--max-yaml-" + limit.removeprefix("max_")  # the CLI option that raises it
        rule = "yaml.limit." + limit.removeprefix("max_")  # yaml.limit.bytes, .depth, .nodes
        issue = ConfigIssue(file, at.line, at.col, field, f"{message} ({option})", rule)
        return YamlLimitError(issue, limit, getattr(self, limit))
