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
SKILLS = RUNNER.parent / "skills"
BACKENDS = RUNNER / "backends"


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


def every_import(path: Path) -> list[str]:
    """Modules imported anywhere in `path`, inside functions too (absolute imports)."""
    found: list[str] = []
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            found.extend(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            found.append(node.module)
    return found


def _under(modules: list[str], package: str) -> list[str]:
    return [m for m in modules if m == package or m.startswith(package + ".")]


@pytest.mark.parametrize("path", sorted(SKILLS.rglob("*.py")), ids=lambda p: str(p.relative_to(SKILLS)))
def test_no_skill_module_imports_the_backends(path):
    """Skills reach a backend through the contract (runner.api), never a backend's own code."""
    assert _under(every_import(path), "runner.backends") == []


@pytest.mark.parametrize("path", sorted(BACKENDS.rglob("*.py")), ids=lambda p: str(p.relative_to(BACKENDS)))
def test_no_backend_module_imports_skills_even_inside_a_function(path):
    """The plant is never the controller's model (the physics split), not even lazily."""
    assert _under(every_import(path), "skills") == []


def test_every_import_sees_imports_inside_functions(tmp_path):
    sample = tmp_path / "sample.py"
    sample.write_text("import numpy\ndef f():\n    from runner.backends.sim import x\n")
    assert _under(every_import(sample), "runner.backends") == ["runner.backends.sim"]


def test_the_check_sees_a_module_level_import_and_ignores_one_inside_a_function(tmp_path):
    sample = tmp_path / "sample.py"
    sample.write_text("import numpy\nfrom skills.push import Push\ndef f():\n    from skills import x\n")
    assert module_level_imports(sample) == ["numpy", "skills.push"]
