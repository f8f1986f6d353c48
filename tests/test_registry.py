"""Skills register by decorator or entry point and are checked against their role when they register."""

from __future__ import annotations

import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
from pydantic import BaseModel
from typer.testing import CliRunner

from runner.api import MotionPlanningSkill, StageResult, StageSkill
from runner.cli import app
from runner.registry import (
    RegistryError,
    RoleNotUniqueError,
    SkillDeclaration,
    SkillRegistry,
    UnknownSkillError,
    WrongRoleError,
    skill,
)

REPO = Path(__file__).resolve().parents[1]


def install_plugin(tmp_path: Path, monkeypatch, body: str, name: str = "wipe") -> Path:
    """A real installed distribution on sys.path declaring a `shelfbot.skills` entry point."""
    (tmp_path / "acme_skills.py").write_text(textwrap.dedent(body))
    dist = tmp_path / "acme_skills-1.0.dist-info"
    dist.mkdir()
    (dist / "METADATA").write_text("Metadata-Version: 2.1\nName: acme-skills\nVersion: 1.0\n")
    (dist / "entry_points.txt").write_text(f"[shelfbot.skills]\n{name} = acme_skills:Wipe\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    sys.modules.pop("acme_skills", None)
    return tmp_path / "acme_skills.py"


PLUGIN = """
    from pydantic import BaseModel
    from runner.api import StageContext, StageResult, StageSkill, skill

    @skill("wipe")
    class Wipe(StageSkill):
        '''Wipe the shelf board before placing.'''
        class Params(BaseModel):
            passes: int = 2

        def run(self, ctx: StageContext) -> StageResult:
            return StageResult(f"{self.params.passes} passes")
"""


def test_builtin_skills_are_registered_with_their_parameters():
    registry = SkillRegistry.default()
    assert {"planned_move", "visual_servo", "slipping_avoidance", "reconnect"} <= set(
        registry.names()
    )
    servo = registry.get("visual_servo")
    assert ("runs", "int", 3, "Servo runs in a row (the thesis runs three).") in servo.parameters()


def test_third_party_skill_arrives_through_the_entry_point_group(tmp_path, monkeypatch):
    install_plugin(tmp_path, monkeypatch, PLUGIN)
    info = SkillRegistry.default().get("wipe")
    assert info.summary == "Wipe the shelf board before placing."
    assert info.origin.startswith("entry point wipe")


def test_plugin_without_params_model_is_refused_at_registration(tmp_path, monkeypatch):
    install_plugin(
        tmp_path,
        monkeypatch,
        PLUGIN.replace("class Params(BaseModel)", "class Settings(BaseModel)"),
    )
    with pytest.raises(RegistryError, match="needs a `Params` pydantic model"):
        SkillRegistry.default()


def test_plugin_that_fails_to_import_names_itself(tmp_path, monkeypatch):
    install_plugin(tmp_path, monkeypatch, "raise ImportError('no numpy here')")
    with pytest.raises(RegistryError, match="wipe.*cannot be imported: no numpy here"):
        SkillRegistry.default()


class Idle(StageSkill):
    """A stage that does nothing (a base for the tests' skills)."""

    class Params(BaseModel):
        pass

    def run(self, ctx) -> StageResult:
        return StageResult("idle")


def test_two_skills_may_not_share_a_name():
    @skill("dup")
    class A(Idle):
        pass

    @skill("dup")
    class B(Idle):
        pass

    registry = SkillRegistry()
    registry.register(A)
    with pytest.raises(RegistryError, match="already taken"):
        registry.register(B)


def test_unknown_skill_lists_the_valid_names():
    with pytest.raises(UnknownSkillError) as err:
        SkillRegistry.default().get("teleport")
    assert "planned_move" in err.value.valid and "visual_servo" in str(err.value)


def test_every_builtin_class_carries_its_declared_params_and_summary():
    """Declarations and classes cannot drift apart: each class loads, with the declared model."""
    from skills.catalog import BUILTIN_SKILLS

    registry = SkillRegistry.default()
    for declaration in BUILTIN_SKILLS:
        info = registry.get(declaration.name)
        assert info.cls.Params is declaration.params is info.params_model
        assert info.cls.__doc__.strip().splitlines()[0] == declaration.summary == info.summary
        assert info.cls.__module__ == declaration.implementation.partition(":")[0]


def test_a_declared_class_whose_params_differ_is_refused_when_first_used(tmp_path, monkeypatch):
    (tmp_path / "acme_drift.py").write_text(
        textwrap.dedent("""
        from pydantic import BaseModel

        class Wipe:
            '''Wipe the shelf board before placing.'''
            class Params(BaseModel):
                passes: int = 2
    """)
    )
    monkeypatch.syspath_prepend(str(tmp_path))

    class Declared(BaseModel):
        passes: int = 3

    registry = SkillRegistry()
    info = registry.declare(
        SkillDeclaration("wipe", "acme_drift:Wipe", Declared, "Wipe the board.")
    )
    assert "acme_drift" not in sys.modules  # declared, not imported
    assert registry.get("wipe").parameters() == [("passes", "int", 3, "")]
    with pytest.raises(
        RegistryError, match="acme_drift:Wipe.Params is not the declared model Declared"
    ):
        info.cls


# Run in a fresh interpreter: validate the shipped tree as `shelfbot validate` does, list the
# skills, optionally use one skill's class (argv[1]), print the heavy modules then imported.
VALIDATE_AND_LIST = """
import sys
from pathlib import Path
import runner.cli
from runner.config import ConfigLoader, yaml_files
from runner.registry import SkillRegistry
from skills.catalog import BUILTIN_SKILLS

registry = SkillRegistry.default()
loader = ConfigLoader(registry)
for f in yaml_files([Path("tasks"), Path("objects"), Path("cells")]):
    loader.load(f)
assert not loader.issues, loader.issues
assert all(registry.get(name).parameters() is not None for name in registry.names())
if sys.argv[1:]:
    registry.get(sys.argv[1]).cls
# Pinocchio (and coal beneath it) stays: validation builds the cell's URDF with Robot.load, as run does.
heavy = ("toppra", "scipy", "matplotlib", "cv2", "ompl", "rerun",
         "runner.backends", "runner.planning", "runner.execution",
         "skills.contact", "skills.servo", *(d.implementation.split(":")[0] for d in BUILTIN_SKILLS))
held = [m for m in sys.modules if any(m == h or m.startswith(h + ".") for h in heavy)]
print(" ".join(sorted(held)))
"""


def imported_by_validation(*use: str) -> list[str]:
    """Heavy modules a fresh interpreter holds after validating the shipped tree (and using `use`)."""
    done = subprocess.run(
        [sys.executable, "-c", VALIDATE_AND_LIST, *use],
        cwd=REPO,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert done.returncode == 0, done.stderr
    return done.stdout.split()


def test_validating_the_shipped_tree_imports_no_planning_simulation_or_plotting():
    """The start-up guard (the speed is measured in bench/bench_cli.py): validation needs each
    skill's name, summary and Params, none of its implementation."""
    assert imported_by_validation() == []


def test_the_guard_sees_a_skill_class_once_it_is_used():
    imported = imported_by_validation("pivot_move")
    assert {"skills.pivot_move", "toppra", "runner.planning.timing", "ompl"} <= set(imported)


def test_a_declared_class_that_fails_to_import_names_itself_when_first_used(tmp_path, monkeypatch):
    (tmp_path / "acme_broken.py").write_text("raise ImportError('no toppra here')\n")
    monkeypatch.syspath_prepend(str(tmp_path))

    class Declared(BaseModel):
        passes: int = 3

    registry = SkillRegistry()
    info = registry.declare(
        SkillDeclaration("wipe", "acme_broken:Wipe", Declared, "Wipe the board.")
    )
    assert info.summary == "Wipe the board." and info.origin == "module acme_broken"
    expected = "'wipe' from module acme_broken: cannot be imported: no toppra here"
    with pytest.raises(RegistryError, match=expected):
        info.cls


def test_a_skill_that_does_not_subclass_its_role_is_refused_where_it_is_defined(
    tmp_path, monkeypatch
):
    path = install_plugin(
        tmp_path, monkeypatch, PLUGIN.replace("class Wipe(StageSkill)", "class Wipe")
    )
    with pytest.raises(
        RegistryError,
        match=rf"'wipe' from entry point .*{path}:5: a stage skill must "
        r"subclass runner.api.StageSkill",
    ):
        SkillRegistry.default()


def test_a_stage_skill_without_run_is_refused_at_registration(tmp_path, monkeypatch):
    install_plugin(tmp_path, monkeypatch, PLUGIN.replace("def run(", "def execute("))
    with pytest.raises(RegistryError, match=r"acme_skills.py:5: a stage skill needs run\(\)"):
        SkillRegistry.default()


def test_a_run_taking_other_arguments_is_refused_naming_both_signatures(tmp_path, monkeypatch):
    install_plugin(
        tmp_path,
        monkeypatch,
        PLUGIN.replace(
            "def run(self, ctx: StageContext)", "def run(self, ctx: StageContext, speed)"
        ),
    )
    with pytest.raises(
        RegistryError,
        match=r"acme_skills.py:5: Wipe.run\(self, ctx, speed\) does not take the "
        r"arguments of StageSkill.run\(self, ctx\)",
    ):
        SkillRegistry.default()


def test_a_constructor_without_params_is_refused():
    @skill("bare")
    class Bare(Idle):
        def __init__(self) -> None:
            super().__init__(Idle.Params())

    with pytest.raises(RegistryError, match=r"Bare.__init__\(self\) does not take the arguments"):
        SkillRegistry().register(Bare)


def test_a_declared_role_the_class_does_not_play_is_refused_when_first_used(tmp_path, monkeypatch):
    (tmp_path / "acme_role.py").write_text(textwrap.dedent(PLUGIN))
    monkeypatch.syspath_prepend(str(tmp_path))
    from acme_role import Wipe

    registry = SkillRegistry()
    info = registry.declare(
        SkillDeclaration("wipe", "acme_role:Wipe", Wipe.Params, "Wipe.", role="tool")
    )
    assert info.role == "tool"  # declared: known without importing the class
    with pytest.raises(RegistryError, match="@skill says role 'stage'.*declared 'tool'"):
        info.cls


def test_builtin_skills_declare_their_roles_and_snapshots():
    registry = SkillRegistry.default()
    assert registry.names("motion_planning") == ["pivot_move"]
    assert registry.names("tool") == ["rub_calibration"]
    assert "planned_move" in registry.names("stage") and "pivot_move" not in registry.names("stage")
    assert [n for n in registry.names() if registry.get(n).snapshots] == ["release", "visual_servo"]
    for name in registry.names():
        registry.get(name).cls  # every built-in class plays its declared role


def test_the_runner_finds_a_role_by_name_or_takes_the_builtin_over_a_plugin():
    registry = SkillRegistry.default()

    @skill("straight_line", role="motion_planning")
    class StraightLine(MotionPlanningSkill):
        """Never pivots."""

        Params = Idle.Params

        def plan(self, planner, q0, theta0, T_world_goal):
            raise NotImplementedError

    registry.register(StraightLine)
    assert registry.for_role("motion_planning").name == "pivot_move"
    assert registry.for_role("motion_planning", "straight_line").cls is StraightLine
    alone = SkillRegistry()
    alone.register(StraightLine)
    assert alone.for_role("motion_planning").name == "straight_line"
    with pytest.raises(RoleNotUniqueError, match="0 tool skills registered"):
        alone.for_role("tool")
    with pytest.raises(
        WrongRoleError,
        match="'planned_move' is a stage skill, not a motion_planning one; "
        "motion_planning skills: pivot_move, straight_line",
    ):
        registry.for_role("motion_planning", "planned_move")


def test_shelfbot_skills_shows_each_role(tmp_path, monkeypatch):
    install_plugin(tmp_path, monkeypatch, PLUGIN)
    output = CliRunner().invoke(app, ["skills"]).output
    assert "pivot_move  [motion_planning]  (module skills.pivot_move)" in output
    assert "rub_calibration  [tool]" in output and "visual_servo  [stage, snapshots]" in output
    assert "wipe  [stage]  (entry point wipe = acme_skills:Wipe)" in output
