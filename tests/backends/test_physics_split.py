"""The physics split of DESIGN.md: the plant never imports the controller's model, not even helpers."""

from __future__ import annotations

import ast
from pathlib import Path

BACKENDS = Path(__file__).resolve().parents[2] / "runner" / "backends"


def imported_modules(path: Path) -> set[str]:
    tree = ast.parse(path.read_text())
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module:
            names.add(node.module)
    return names


def test_no_backend_module_imports_skills() -> None:
    modules = sorted(BACKENDS.rglob("*.py"))
    assert len(modules) > 10
    offenders = {
        str(p.relative_to(BACKENDS)): sorted(
            m for m in imported_modules(p) if m.split(".")[0] == "skills"
        )
        for p in modules
    }
    assert {p: m for p, m in offenders.items() if m} == {}
