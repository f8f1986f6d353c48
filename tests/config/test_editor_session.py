"""What an editor shows with the shipped schemas, asked of a real YAML language server (Red Hat's
yaml-language-server, the one VS Code, Neovim and Helix run): no diagnostic on any shipped YAML, a
misspelt stage parameter underlined at its line, a stage's parameters completed with their
descriptions. Skipped where the server is not installed (`npm install -g yaml-language-server`)."""

from __future__ import annotations

import os
import shutil
from collections.abc import Iterator
from pathlib import Path

import pytest

from runner.config.config_schema import modeline
from runner.registry import SkillRegistry
from tests.config.language_server import LanguageServer
from tests.config.test_config_schema import REPO, SCHEMAS, shipped_yaml

SERVER = os.environ.get("YAML_LANGUAGE_SERVER") or shutil.which("yaml-language-server")
pytestmark = pytest.mark.skipif(SERVER is None, reason="yaml-language-server is not installed")


@pytest.fixture(scope="module")
def server() -> Iterator[LanguageServer]:
    started = LanguageServer([str(SERVER), "--stdio"], REPO)
    yield started
    started.close()


def pipeline_file(path: Path, stage: str) -> Path:
    """A one-stage pipeline at `path`, its stage written in block style after `- name: servo`."""
    path.write_text(
        f"{modeline(path, 'pipeline', SCHEMAS)}\nkind: pipeline\nname: p\nstages:\n"
        f"  - name: servo\n{stage}",
        encoding="utf-8",
    )
    return path


def servo_stage(path: Path, params: str) -> Path:
    """A one-stage pipeline at `path`, its visual_servo params written in block style."""
    return pipeline_file(path, f"    skill: visual_servo\n    params:\n{params}")


def test_no_shipped_yaml_gets_a_diagnostic(server: LanguageServer):
    found = {path.relative_to(REPO): server.open(path) for path in shipped_yaml()}
    assert len(found) >= 35
    assert {path: d for path, d in found.items() if d} == {}


def test_a_misspelt_stage_parameter_is_underlined_at_its_line(server, tmp_path):
    path = servo_stage(tmp_path / "misspelt.yaml", "      runs: 3\n      gian: 0.5\n")
    [diagnostic] = server.open(path)
    assert diagnostic["range"]["start"] == {"line": 8, "character": 6}
    assert "gian" in diagnostic["message"]


def test_a_stage_completes_its_skills_parameters_with_descriptions(server, tmp_path):
    path = servo_stage(tmp_path / "complete.yaml", "      runs: 3\n      \n")
    server.open(path)
    result = server.at("textDocument/completion", path, 8, 6)
    items = result["items"] if isinstance(result, dict) else result
    shown = {item["label"]: str(item.get("documentation", "")) for item in items}
    fields = SkillRegistry.default().get("visual_servo").params_model.model_fields
    assert set(shown) == set(fields) - {"runs"}
    for name in shown:
        assert fields[name].description in shown[name], name
    hover = server.at("textDocument/hover", path, 7, 7)
    assert fields["runs"].description in hover["contents"]["value"]


def test_a_stages_skill_completes_with_the_stage_skills(server, tmp_path):
    path = pipeline_file(tmp_path / "skill.yaml", "    skill: \n")
    server.open(path)
    result = server.at("textDocument/completion", path, 5, 11)
    items = result["items"] if isinstance(result, dict) else result
    assert sorted(item["label"] for item in items) == SkillRegistry.default().names("stage")
