"""The shipped schemas are what `shelfbot schema` writes, and an editor reading them (jsonschema,
independent of pydantic) accepts every shipped YAML and completes each stage's skill parameters."""

from __future__ import annotations

import json
import re
import typing
from collections import defaultdict
from pathlib import Path
from typing import Any

import jsonschema
import pytest
from pydantic import BaseModel
from typer.testing import CliRunner

from runner.cli import app
from runner.config.config_schema import config_models, modeline, schema_file
from runner.config.yaml_source import YamlSource, read_yaml
from runner.registry import SkillRegistry
from skills.catalog import BUILTIN_SKILLS
from tests.test_registry import PLUGIN, install_plugin

REPO = Path(__file__).resolve().parents[2]
SCHEMAS = REPO / "schemas"
SHIPPED_FOLDERS = ("objects", "cells", "tasks", "examples", "tests")
UNIT = re.compile(r"\[[^\]]+\]")  # '[m]', '[N s/m^3]', '[-]'


def shipped_yaml() -> list[Path]:
    """Every YAML file the repository ships as a good example (the broken corpus left out)."""
    found = (p for folder in SHIPPED_FOLDERS for p in (REPO / folder).rglob("*.yaml"))
    return sorted(p for p in found if "bad" not in p.relative_to(REPO).parts)


def shipped_schema(kind: str) -> dict[str, Any]:
    return json.loads(schema_file(SCHEMAS, kind).read_text(encoding="utf-8"))


DRAFTS = (jsonschema.Draft7Validator, jsonschema.Draft202012Validator)  # editors read draft 7


def validator(kind: str, draft: type = jsonschema.Draft202012Validator) -> Any:
    schema = shipped_schema(kind)
    draft.check_schema(schema)
    return draft(schema)


def leaf_errors(error: jsonschema.ValidationError) -> list[jsonschema.ValidationError]:
    """The errors an editor shows: in a oneOf, those of the branches whose tag (`const`) matches."""
    if not error.context:
        return [error]
    branches = defaultdict(list)
    for sub in error.context:
        branches[sub.relative_schema_path[0]].append(sub)
    matching = [subs for subs in branches.values() if all(e.validator != "const" for e in subs)]
    return [leaf for subs in matching for e in subs for leaf in leaf_errors(e)]


def stage_schema(skill: str) -> dict[str, Any]:
    """The pipeline schema's stage for `skill`, and its resolved `params` schema."""
    schema = shipped_schema("pipeline")
    defs = schema["$defs"]
    stages = schema["properties"]["stages"]["items"]["else"]["else"]  # not a fallback or retry
    branches = [defs[ref["$ref"].rsplit("/", 1)[1]] for ref in stages["oneOf"]]
    [stage] = [b for b in branches if b["properties"]["skill"].get("const") == skill]
    params = stage["properties"]["params"]
    return {**stage, "params": defs[params["$ref"].rsplit("/", 1)[1]], "params_field": params}


def test_the_shipped_schemas_are_what_shelfbot_schema_writes(tmp_path: Path):
    result = CliRunner().invoke(app, ["schema", "--out", str(tmp_path)])
    assert result.exit_code == 0, result.output
    written = sorted(p.name for p in tmp_path.iterdir())
    assert written == sorted(p.name for p in SCHEMAS.glob("*.schema.json")), written
    for name in written:
        assert (tmp_path / name).read_text() == (SCHEMAS / name).read_text(), (
            f"schemas/{name} is stale: run `shelfbot schema --out schemas`"
        )


def test_every_shipped_yaml_starts_with_the_modeline_of_its_kind():
    files = shipped_yaml()
    assert len(files) >= 35
    for path in files:
        first = path.read_text(encoding="utf-8").splitlines()[0]
        kind = read_yaml(path).data["kind"]
        assert first == modeline(path, kind, SCHEMAS), path
        target = (path.parent / first.split("$schema=", 1)[1]).resolve()
        assert target == schema_file(SCHEMAS, kind).resolve() and target.is_file()


def test_every_shipped_yaml_validates_against_the_shipped_schema():
    kinds: set[str] = set()
    for path in shipped_yaml():
        data = read_yaml(path).data
        for draft in DRAFTS:
            errors = [e.message for e in validator(data["kind"], draft).iter_errors(data)]
            assert errors == [], f"{path} ({draft.__name__}): {errors}"
        kinds.add(data["kind"])
    assert kinds == {"object", "cell", "pipeline", "task"}


def test_a_stage_completes_with_its_skills_parameter_names_and_descriptions():
    registry = SkillRegistry.default()
    for name in registry.names("stage"):
        model = registry.get(name).params_model
        stage = stage_schema(name)
        properties = stage["params"]["properties"]
        assert list(properties) == list(model.model_fields), name
        for field, info in model.model_fields.items():
            assert properties[field]["description"] == info.description, (name, field)
        assert stage["params"]["additionalProperties"] is False
        assert stage["params_field"]["description"]
        assert registry.get(name).summary in stage["properties"]["skill"]["description"]


def test_only_stage_skills_may_be_named_by_a_stage():
    registry = SkillRegistry.default()
    skills = {b["properties"]["skill"]["const"] for b in _branches()}
    assert skills == set(registry.names("stage"))
    assert set(registry.names()) - skills, "the registry also holds tools and planners"


def _branches() -> list[dict[str, Any]]:
    schema = shipped_schema("pipeline")
    refs = schema["properties"]["stages"]["items"]["else"]["else"]["oneOf"]
    return [schema["$defs"][r["$ref"].rsplit("/", 1)[1]] for r in refs]


def misspelt_pipeline(tmp_path: Path) -> tuple[Path, YamlSource]:
    """The shipped pipeline with the servo stage's `gain` misspelt `gian`."""
    text = (REPO / "tasks" / "pipelines" / "pick_and_place.yaml").read_text(encoding="utf-8")
    path = tmp_path / "tasks" / "pipelines" / "misspelt.yaml"
    path.parent.mkdir(parents=True)
    path.write_text(text.replace("params: {gain: 0.8", "params: {gian: 0.8"), encoding="utf-8")
    return path, read_yaml(path)


@pytest.mark.parametrize("draft", DRAFTS)
def test_a_misspelt_stage_parameter_fails_the_editor_check_at_its_line(tmp_path: Path, draft):
    path, src = misspelt_pipeline(tmp_path)
    [error] = list(validator("pipeline", draft).iter_errors(src.data))
    [leaf] = leaf_errors(error)
    assert (leaf.validator, list(leaf.absolute_path)) == (
        "additionalProperties",
        ["stages", 1, "params"],
    )
    assert "'gian' was unexpected" in leaf.message
    at = src.position(("stages", 1, "params", "gian"), key=True)
    assert path.read_text().splitlines()[at.line - 1].count("gian: 0.8") == 1


def test_a_misspelt_stage_parameter_fails_validate_at_its_line(tmp_path: Path, monkeypatch):
    path, src = misspelt_pipeline(tmp_path)
    monkeypatch.chdir(tmp_path)
    result = CliRunner().invoke(app, ["validate", str(path)])
    assert result.exit_code == 2
    line, col = src.position(("stages", 1, "params", "gian"), key=True)
    expected = f"tasks/pipelines/misspelt.yaml:{line}:{col}: stages[1].params.gian: unknown key"
    assert expected in result.output, result.output
    assert "Traceback" not in result.output


def test_a_third_party_skill_joins_the_pipeline_schema(tmp_path: Path, monkeypatch):
    (tmp_path / "site").mkdir()
    install_plugin(tmp_path / "site", monkeypatch, PLUGIN)
    result = CliRunner().invoke(app, ["schema", "--out", str(tmp_path / "schemas")])
    assert result.exit_code == 0, result.output
    schema = json.loads((tmp_path / "schemas" / "pipeline.schema.json").read_text())
    params = schema["$defs"]["Params"]  # the plugin's model, as its author named it
    assert params["properties"]["passes"] == {"default": 2, "title": "Passes", "type": "integer"}
    stage = {"name": "clean", "skill": "wipe", "params": {"passes": 3}}
    data = {"kind": "pipeline", "name": "p", "stages": [stage]}
    jsonschema.validate(data, schema)
    stage["params"] = {"passes": "three"}
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(data, schema)


def test_the_typed_pipeline_accepts_what_the_loader_accepts_and_types_params():
    model = config_models(SkillRegistry.default())["pipeline"]
    pipelines = [p for p in shipped_yaml() if read_yaml(p).data["kind"] == "pipeline"]
    assert len(pipelines) >= 3
    for path in pipelines:
        typed = model.model_validate(read_yaml(path).data)
        assert all(isinstance(stage.params, BaseModel) for stage in typed.flat_stages)
    data = read_yaml(pipelines[0]).data
    with pytest.raises(ValueError, match="skill"):
        model.model_validate({**data, "stages": [{"name": "x", "skill": "no_such_skill"}]})


def _members(annotation: Any) -> list[Any]:
    args = typing.get_args(annotation)
    return [m for a in args for m in _members(a)] if args else [annotation]


def _models(roots: list[type[BaseModel]]) -> list[type[BaseModel]]:
    """`roots` and every model their fields hold, each once."""
    found: list[type[BaseModel]] = []
    todo = list(roots)
    while todo:
        model = todo.pop()
        if model not in found:
            found.append(model)
            todo += [
                m
                for info in model.model_fields.values()
                for m in _members(info.annotation)
                if isinstance(m, type) and issubclass(m, BaseModel)
            ]
    return found


def builtin_skills() -> SkillRegistry:
    """The shipped skills only (an installed plugin's models are its author's to describe)."""
    registry = SkillRegistry()
    for declaration in BUILTIN_SKILLS:
        registry.declare(declaration)
    return registry


def test_every_field_of_every_config_model_has_a_description_and_a_unit():
    models = _models(list(config_models(builtin_skills()).values()))
    assert len(models) >= 30
    for model in models:
        for name, info in model.model_fields.items():
            where = f"{model.__name__}.{name}"
            assert info.description, f"{where} has no description"
            if float in _members(info.annotation):
                assert UNIT.search(info.description), f"{where} gives no unit: [m], [-] ..."


def test_the_editor_mapping_sends_each_shipped_yaml_to_its_kinds_schema():
    settings = json.loads((REPO / ".vscode" / "settings.json").read_text(encoding="utf-8"))
    mapped: dict[Path, list[str]] = defaultdict(list)
    for schema, globs in settings["yaml.schemas"].items():
        kind = Path(schema).name.split(".")[0]
        assert (REPO / schema).is_file(), schema
        for pattern in globs:
            for path in REPO.glob(pattern):
                mapped[path.resolve()].append(kind)
    for path in shipped_yaml():
        assert mapped[path.resolve()] == [read_yaml(path).data["kind"]], path


def test_schema_into_a_file_fails_in_one_line_and_writes_nothing(tmp_path: Path):
    blocker = tmp_path / "schemas"
    blocker.write_text("a file")
    result = CliRunner().invoke(app, ["schema", "--out", str(blocker / "sub")])
    assert result.exit_code == 2
    assert result.output.count("\n") == 1 and "is a file, not a folder" in result.output
    assert sorted(p.name for p in tmp_path.iterdir()) == ["schemas"]


def test_a_stage_naming_a_planner_fails_the_editor_check_and_validate(tmp_path: Path, monkeypatch):
    path = tmp_path / "planner_stage.yaml"
    path.write_text(
        "kind: pipeline\nname: p\nstages:\n  - {name: odd, skill: pivot_move, params: {}}\n",
        encoding="utf-8",
    )
    data = read_yaml(path).data
    [error] = list(validator("pipeline").iter_errors(data))
    assert list(error.absolute_path) == ["stages", 0] and not leaf_errors(error)
    monkeypatch.chdir(tmp_path)
    result = CliRunner().invoke(app, ["validate", path.name])
    assert result.exit_code == 2
    assert result.output.startswith(
        "planner_stage.yaml:4:24: stages[0].skill: skill 'pivot_move' is a motion_planning "
        "skill, not a stage one; stage skills: interpolated_move, planned_move"
    ), result.output
