"""Skills register by decorator or entry point and are checked when they register."""

from __future__ import annotations

import sys
import textwrap
from pathlib import Path

import pytest
from pydantic import BaseModel

from runner.registry import RegistryError, SkillRegistry, UnknownSkillError, skill


def install_plugin(tmp_path: Path, monkeypatch, body: str, name: str = "wipe") -> None:
    """A real installed distribution on sys.path declaring a `shelfbot.skills` entry point."""
    (tmp_path / "acme_skills.py").write_text(textwrap.dedent(body))
    dist = tmp_path / "acme_skills-1.0.dist-info"
    dist.mkdir()
    (dist / "METADATA").write_text("Metadata-Version: 2.1\nName: acme-skills\nVersion: 1.0\n")
    (dist / "entry_points.txt").write_text(f"[shelfbot.skills]\n{name} = acme_skills:Wipe\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    sys.modules.pop("acme_skills", None)


PLUGIN = """
    from pydantic import BaseModel
    from runner.registry import skill

    @skill("wipe")
    class Wipe:
        '''Wipe the shelf board before placing.'''
        class Params(BaseModel):
            passes: int = 2
"""


def test_builtin_skills_are_registered_with_their_parameters():
    registry = SkillRegistry.default()
    assert {"planned_move", "visual_servo", "slipping_avoidance", "reconnect"} <= set(registry.names())
    servo = registry.get("visual_servo")
    assert ("runs", "int", 3, "Servo runs in a row (the thesis runs three).") in servo.parameters()


def test_third_party_skill_arrives_through_the_entry_point_group(tmp_path, monkeypatch):
    install_plugin(tmp_path, monkeypatch, PLUGIN)
    info = SkillRegistry.default().get("wipe")
    assert info.summary == "Wipe the shelf board before placing."
    assert info.origin.startswith("entry point wipe")


def test_plugin_without_params_model_is_refused_at_registration(tmp_path, monkeypatch):
    install_plugin(tmp_path, monkeypatch, PLUGIN.replace("class Params(BaseModel)", "class Settings(BaseModel)"))
    with pytest.raises(RegistryError, match="needs a `Params` pydantic model"):
        SkillRegistry.default()


def test_plugin_that_fails_to_import_names_itself(tmp_path, monkeypatch):
    install_plugin(tmp_path, monkeypatch, "raise ImportError('no numpy here')")
    with pytest.raises(RegistryError, match="wipe.*cannot be imported: no numpy here"):
        SkillRegistry.default()


def test_two_skills_may_not_share_a_name():
    @skill("dup")
    class A:
        class Params(BaseModel):
            pass

    @skill("dup")
    class B:
        class Params(BaseModel):
            pass

    registry = SkillRegistry()
    registry.register(A)
    with pytest.raises(RegistryError, match="already taken"):
        registry.register(B)


def test_unknown_skill_lists_the_valid_names():
    with pytest.raises(UnknownSkillError) as err:
        SkillRegistry.default().get("teleport")
    assert "planned_move" in err.value.valid and "visual_servo" in str(err.value)
