"""How much one YAML file may cost to read, so that no file can hang or crash the reader."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from runner.config.exceptions import ConfigIssue, YamlLimitError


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
        message = f"file is {size} bytes, over the limit of {self.max_bytes} (--max-yaml-bytes)"
        return YamlLimitError(ConfigIssue(file, 1, 1, "", message), "max_bytes", self.max_bytes)

    def too_deep(self, file: Path, line: int, col: int, field: str) -> YamlLimitError:
        """The error for a value nested more than max_depth levels, written at line:col."""
        message = f"nested deeper than the limit of {self.max_depth} levels (--max-yaml-depth)"
        return YamlLimitError(ConfigIssue(file, line, col, field, message), "max_depth", self.max_depth)

    def too_many_nodes(self, file: Path, line: int, col: int, field: str) -> YamlLimitError:
        """The error for a file whose node max_nodes + 1 (aliases expanded) is at line:col."""
        message = (f"more than the limit of {self.max_nodes} nodes, counting every alias expansion "
                   "(--max-yaml-nodes)")
        return YamlLimitError(ConfigIssue(file, line, col, field, message), "max_nodes", self.max_nodes)
