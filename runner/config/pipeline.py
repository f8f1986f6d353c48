"""A pipeline: the ordered stages a job runs, each a registered skill with its parameters."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import Field

from runner.config.types import Name, StrictModel, unique_names


class Stage(StrictModel):
    """One step of a job: which skill runs and with which parameters."""

    name: Name = Field(description="Stage name, unique in the pipeline; shown in reports.")
    skill: Name = Field(description="Registered skill name (see `shelfbot skills`).")
    params: dict[str, Any] = Field(
        default_factory=dict, description="Skill parameters, checked against the skill."
    )


class PipelineConfig(StrictModel):
    """A pipeline: one YAML file, usually in tasks/pipelines/."""

    kind: Literal["pipeline"] = Field(description="Always 'pipeline'.")
    name: Name = Field(description="Pipeline name.")
    stages: list[Stage] = Field(min_length=1, description="Stages in execution order.")

    _unique_stages = unique_names("stages", "stage")
