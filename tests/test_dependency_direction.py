"""The import contract, both ways (docs/architecture.md, "Import rules").

- skills/ and runner/backends/ import from the runner only its public contract `runner.api`
  (a backend its own package too), in every module, inside functions too;
- the runner reaches skills only through the registry's dynamic loading (the catalog and entry
  points, imported inside `SkillRegistry.default`): no runner module imports `skills` when it is
  imported itself, and no module but the registry imports it at all; the backends never do;
- the contract's core (runner.api without its engine facades) loads nothing of the engine.
- a stage reaches the executor only through its StageContext: no skill touches the context's
  control loop, trace, collision worlds or backend.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

RUNNER = Path(__file__).resolve().parent.parent / "runner"
SKILLS = RUNNER.parent / "skills"
BACKENDS = RUNNER / "backends"
API = RUNNER / "api"
# runner.api modules that re-export engine services (they import the engine by design).
FACADES = {
    "config.py",
    "failures.py",
    "images.py",
    "motion.py",
    "planning.py",
    "robot_model.py",
    "scene.py",
}
# The one runner module allowed to name skills: it imports the built-in catalog when asked for.
REGISTRY = RUNNER / "registry.py"
# What a stage must not reach through its context (the executor's own state).
ENGINE_ATTRIBUTES = {"loop", "trace", "worlds", "backend", "plan", "obstacles"}


def _typing_only(node: ast.stmt) -> bool:
    """`if TYPE_CHECKING:` (its body never runs)."""
    return (
        isinstance(node, ast.If)
        and isinstance(node.test, ast.Name)
        and node.test.id == "TYPE_CHECKING"
    )


def module_level_imports(path: Path, typing_only: bool = True) -> list[str]:
    """Modules imported by statements that run when `path` is imported (not inside functions or
    classes' methods); `typing_only=False` leaves out the `if TYPE_CHECKING:` blocks too."""
    found: list[str] = []

    def visit(nodes: list[ast.stmt]) -> None:
        for node in nodes:
            if not typing_only and _typing_only(node):
                continue
            if isinstance(node, ast.Import):
                found.extend(alias.name for alias in node.names)
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                found.append(node.module)
            elif isinstance(node, (ast.If, ast.Try, ast.With, ast.ClassDef)):
                visit(
                    [
                        *node.body,
                        *getattr(node, "orelse", []),
                        *getattr(node, "finalbody", []),
                        *[s for h in getattr(node, "handlers", []) for s in h.body],
                    ]
                )

    visit(ast.parse(path.read_text(), str(path)).body)
    return found


@pytest.mark.parametrize(
    "path", sorted(RUNNER.rglob("*.py")), ids=lambda p: str(p.relative_to(RUNNER))
)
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


@pytest.mark.parametrize(
    "path", sorted(SKILLS.rglob("*.py")), ids=lambda p: str(p.relative_to(SKILLS))
)
def test_no_skill_module_imports_the_backends(path):
    """Skills reach a backend through the contract (runner.api), never a backend's own code."""
    assert _under(every_import(path), "runner.backends") == []


@pytest.mark.parametrize(
    "path", sorted(BACKENDS.rglob("*.py")), ids=lambda p: str(p.relative_to(BACKENDS))
)
def test_no_backend_module_imports_skills_even_inside_a_function(path):
    """The plant is never the controller's model (the physics split), not even lazily."""
    assert _under(every_import(path), "skills") == []


def test_every_import_sees_imports_inside_functions(tmp_path):
    sample = tmp_path / "sample.py"
    sample.write_text("import numpy\ndef f():\n    from runner.backends.sim import x\n")
    assert _under(every_import(sample), "runner.backends") == ["runner.backends.sim"]


def test_the_check_sees_a_module_level_import_and_ignores_one_inside_a_function(tmp_path):
    sample = tmp_path / "sample.py"
    sample.write_text(
        "import numpy\nfrom skills.push import Push\ndef f():\n    from skills import x\n"
    )
    assert module_level_imports(sample) == ["numpy", "skills.push"]


def _outside_contract(modules: list[str], own: str | None = None) -> list[str]:
    """The runner modules among `modules` that are neither runner.api nor under `own`."""
    allowed = ("runner.api",) + ((own,) if own else ())
    return [
        m
        for m in _under(modules, "runner")
        if not any(m == a or m.startswith(a + ".") for a in allowed)
    ]


@pytest.mark.parametrize(
    "path", sorted(SKILLS.rglob("*.py")), ids=lambda p: str(p.relative_to(SKILLS))
)
def test_skills_import_from_the_runner_only_its_contract(path):
    assert _outside_contract(every_import(path)) == []


@pytest.mark.parametrize(
    "path", sorted(BACKENDS.rglob("*.py")), ids=lambda p: str(p.relative_to(BACKENDS))
)
def test_backends_import_from_the_runner_only_the_contract_and_their_own_package(path):
    assert _outside_contract(every_import(path), "runner.backends") == []


@pytest.mark.parametrize(
    "path",
    sorted(p for p in RUNNER.rglob("*.py") if p != REGISTRY),
    ids=lambda p: str(p.relative_to(RUNNER)),
)
def test_no_runner_module_but_the_registry_imports_skills_even_inside_a_function(path):
    assert _under(every_import(path), "skills") == []


@pytest.mark.parametrize(
    "path", sorted(p for p in API.glob("*.py") if p.name not in FACADES), ids=lambda p: p.name
)
def test_the_contract_core_loads_nothing_of_the_engine(path):
    """Typing-only imports (under `if TYPE_CHECKING:`) name engine types without loading them."""
    engine_free = (
        "runner.exceptions",
        "runner.strict_json",
    )  # the root error, the report's numbers
    loaded = [m for m in module_level_imports(path, typing_only=False) if m not in engine_free]
    assert _outside_contract(loaded) == []


def engine_attributes(path: Path) -> list[str]:
    """`ctx.<name>` uses of the executor's own state in `path`."""
    return [
        f"{path.name}:{node.lineno}: ctx.{node.attr}"
        for node in ast.walk(ast.parse(path.read_text()))
        if isinstance(node, ast.Attribute)
        and isinstance(node.value, ast.Name)
        and node.value.id == "ctx"
        and node.attr in ENGINE_ATTRIBUTES
    ]


@pytest.mark.parametrize(
    "path", sorted(SKILLS.rglob("*.py")), ids=lambda p: str(p.relative_to(SKILLS))
)
def test_no_skill_reaches_past_its_stage_context(path):
    assert engine_attributes(path) == []


def test_the_checks_see_what_they_forbid(tmp_path):
    sample = tmp_path / "sample.py"
    sample.write_text(
        "from runner.api.motion import x\nimport runner.backends.sim\n"
        "def f(ctx):\n    from runner.robot import Robot\n    ctx.loop.step(0)\n"
    )
    assert _outside_contract(every_import(sample)) == ["runner.backends.sim", "runner.robot"]
    assert _outside_contract(every_import(sample), "runner.backends") == ["runner.robot"]
    assert engine_attributes(sample) == ["sample.py:5: ctx.loop"]
    typed = tmp_path / "typed.py"
    typed.write_text(
        "from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from runner.robot import Robot\n"
    )
    assert module_level_imports(typed, typing_only=False) == ["typing"]
