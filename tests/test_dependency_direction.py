"""Dependency direction: skills depend on the runner, never the other way round (DESIGN.md layout).

The runner reaches skills only through the registry's dynamic loading (built-in module names and
entry points imported inside `SkillRegistry.default`), so no runner module imports `skills` when
it is imported itself.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

RUNNER = Path(__file__).resolve().parent.parent / "runner"


def module_level_imports(path: Path) -> list[str]:
    """Modules imported by statements that run when `path` is imported (not inside functions or classes' methods)."""
    found: list[str] = []

    def visit(nodes: list[ast.stmt]) -> None:
        for node in nodes:
            if isinstance(node, ast.Import):
                found.extend(alias.name for alias in node.names)
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                found.append(node.module)
            elif isinstance(node, (ast.If, ast.Try, ast.With, ast.ClassDef)):
                visit([*node.body, *getattr(node, "orelse", []), *getattr(node, "finalbody", []),
                       *[s for h in getattr(node, "handlers", []) for s in h.body]])
    visit(ast.parse(path.read_text(), str(path)).body)
    return found


@pytest.mark.parametrize("path", sorted(RUNNER.rglob("*.py")), ids=lambda p: str(p.relative_to(RUNNER)))
def test_no_runner_module_imports_skills_at_module_level(path):
    skills = [m for m in module_level_imports(path) if m == "skills" or m.startswith("skills.")]
    assert skills == [], f"{path.relative_to(RUNNER.parent)} imports {skills}"


def test_the_check_sees_a_module_level_import_and_ignores_one_inside_a_function(tmp_path):
    sample = tmp_path / "sample.py"
    sample.write_text("import numpy\nfrom skills.push import Push\ndef f():\n    from skills import x\n")
    assert module_level_imports(sample) == ["numpy", "skills.push"]
