"""The JSON Schemas of the four kinds of file, which `shelfbot schema` writes and schemas/ ships.

Editors read them through the `# yaml-language-server: $schema=…` modeline atop each file (a
path relative to that file) or `.vscode/settings.json`. The pipeline's schema is typed per skill
(runner.config.pipeline.typed_pipeline) from the registry it is generated with, so a third-party
skill's parameters complete once its package is installed and the schemas are written again.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

from pydantic import BaseModel

from runner import strict_json
from runner.config.loader import KINDS
from runner.config.pipeline import StageSkill, typed_pipeline
from runner.registry import SkillRegistry
from runner.run_folder import check_output

MODELINE = "# yaml-language-server: $schema="


def stage_skills(registry: SkillRegistry) -> list[StageSkill]:
    """The skills a pipeline stage may name (role `stage`), sorted by name."""
    infos = [registry.get(name) for name in registry.names("stage")]
    return [StageSkill(info.name, info.summary, info.params_model) for info in infos]


def config_models(registry: SkillRegistry) -> dict[str, type[BaseModel]]:
    """kind -> the model its schema is generated from (the pipeline typed per skill)."""
    return {**KINDS, "pipeline": typed_pipeline(stage_skills(registry))}


def config_schemas(registry: SkillRegistry) -> dict[str, dict[str, Any]]:
    """kind -> its JSON Schema. Pydantic writes draft 2020-12 in keywords draft 7 shares; no
    `$schema` is declared, so editors that read only draft 7 (older YAML language servers) take
    it too, and the tests check the shipped files under both drafts."""
    return {kind: model.model_json_schema() for kind, model in config_models(registry).items()}


def schema_file(folder: Path, kind: str) -> Path:
    """Where the schema of `kind` is in `folder`: `<kind>.schema.json`."""
    return folder / f"{kind}.schema.json"


def schema_text(schema: dict[str, Any]) -> str:
    """The file text of a schema: strict JSON, indented by 2, a final newline."""
    return strict_json.dumps(schema, indent=2) + "\n"


def write_schemas(out: Path, registry: SkillRegistry) -> list[Path]:
    """Write every kind's schema into `out` (each file replaced whole, never half-written);
    OutputFolderError before writing anything when `out` cannot be made or written."""
    schemas = config_schemas(registry)
    check_output(out).mkdir(parents=True, exist_ok=True)
    written = [schema_file(out, kind) for kind in schemas]
    for target, schema in zip(written, schemas.values(), strict=True):
        _replace(target, schema_text(schema))
    return written


def _replace(target: Path, text: str) -> None:
    """Write `text` beside `target`, then rename it over `target` (never a half-written file)."""
    partial = target.with_name(f".{target.name}.partial")
    try:
        partial.write_text(text, encoding="utf-8")
        os.replace(partial, target)
    finally:
        partial.unlink(missing_ok=True)


def modeline(path: Path, kind: str, folder: Path) -> str:
    """The modeline pointing the YAML file `path` at the schema of `kind` in `folder`."""
    relative = os.path.relpath(schema_file(folder, kind).resolve(), path.resolve().parent)
    return MODELINE + Path(relative).as_posix()
