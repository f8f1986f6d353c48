"""A pipeline: the ordered stages a job runs, each a registered skill with its parameters.

A file is loaded as `PipelineConfig` (any skill name, `params` an open mapping) and each stage's
`params` is then checked against its skill's `Params` through the skill registry, so a skill
registered by entry point is checked like a built-in. `typed_pipeline` is the same file typed per
skill: a union discriminated on `skill:` whose members carry their skill's `Params`, from which
`shelfbot schema` writes the pipeline schema (so an editor completes a stage's parameters).
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from typing import Annotated, Any, Literal, NamedTuple, Union

from pydantic import BaseModel, Field, create_model

from runner.config.plan_request import PICK_AND_PLACE, PlanRequestConfig
from runner.config.types import Name, StrictModel, unique_names

SKILL_DESCRIPTION = "Registered skill name (see `shelfbot skills`)."


class Stage(StrictModel):
    """One step of a job: which skill runs and with which parameters."""

    name: Name = Field(description="Stage name, unique in the pipeline; shown in reports.")
    skill: Name = Field(description=SKILL_DESCRIPTION)
    params: dict[str, Any] = Field(
        default_factory=dict, description="Skill parameters, checked against the skill."
    )
    plan: PlanRequestConfig | None = Field(
        default=None,
        description="What the planner plans for this stage (a request of the chain, 4.5); "
        "the stage's `request:` or a later stage's names it.",
    )


class PipelineConfig(StrictModel):
    """A pipeline: one YAML file, usually in tasks/pipelines/."""

    kind: Literal["pipeline"] = Field(description="Always 'pipeline'.")
    name: Name = Field(description="Pipeline name.")
    stages: list[Stage] = Field(min_length=1, description="Stages in execution order.")

    _unique_stages = unique_names("stages", "stage")

    @property
    def requests(self) -> tuple[PlanRequestConfig, ...]:
        """The planned requests in stage order; the chain of 4.5 (R1..R5) when none is declared."""
        declared = tuple(s.plan for s in self.stages if s.plan is not None)
        return declared or PICK_AND_PLACE


class StageSkill(NamedTuple):
    """A skill a stage may name, as the typed pipeline needs it: name, summary, Params model."""

    name: str
    summary: str
    params: type[BaseModel]


def _class_name(skill: str) -> str:
    """'PlannedMoveStage' for the skill 'planned_move'."""
    return "".join(part[:1].upper() + part[1:] for part in re.split(r"[_.\-]", skill)) + "Stage"


def _params_field(skill: StageSkill) -> Any:
    """`params` of a `skill` stage: required when its Params has a required field."""
    text = f"Parameters of the `{skill.name}` skill ({skill.params.__name__})."
    if any(info.is_required() for info in skill.params.model_fields.values()):
        return Field(description=text)
    return Field(default_factory=skill.params, description=text)


def typed_stage(skill: StageSkill) -> type[Stage]:
    """The Stage naming `skill`: `skill:` is its name, `params` its Params model."""
    summary = f"The `{skill.name}` skill: {skill.summary}" if skill.summary else SKILL_DESCRIPTION
    stage: type[Stage] = create_model(
        _class_name(skill.name),
        __base__=Stage,
        __doc__=f"A `{skill.name}` stage.",
        skill=(Literal[skill.name], Field(description=summary)),
        params=(skill.params, _params_field(skill)),
    )
    return stage


def typed_pipeline(skills: Sequence[StageSkill]) -> type[PipelineConfig]:
    """PipelineConfig whose stages are the union of `skills`' typed stages, on `skill:`."""
    members = tuple(typed_stage(s) for s in skills)
    member: Any = members[0] if len(members) == 1 else Stage
    if len(members) > 1:
        member = Annotated[Union[members], Field(discriminator="skill")]  # noqa: UP007
    pipeline: type[PipelineConfig] = create_model(
        "PipelineConfig",
        __base__=PipelineConfig,
        __doc__=PipelineConfig.__doc__,
        stages=(list[member], Field(min_length=1, description="Stages in execution order.")),
    )
    return pipeline
