"""A pipeline: the ordered stages a job runs, each a registered skill with its parameters.

A file is loaded as `PipelineConfig` (any skill name, `params` an open mapping) and each stage's
`params` is then checked against its skill's `Params` through the skill registry, so a skill
registered by entry point is checked like a built-in. `typed_pipeline` is the same file typed per
skill: a union discriminated on `skill:` whose members carry their skill's `Params`, from which
`shelfbot schema` writes the pipeline schema (so an editor completes a stage's parameters).

A step of the pipeline is a stage or a container of stages (runner.execution.pipeline_steps
runs them): a `fallback` of alternatives tried in order, a `retry` of stages run again after a
failure; each step says what its failure does (`on_failure`).
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from typing import Annotated, Any, Literal, NamedTuple, Union

from pydantic import BaseModel, Discriminator, Field, Tag, create_model, field_validator

from runner.config.plan_request import PICK_AND_PLACE, PlanRequestConfig
from runner.config.types import Name, StrictModel, require_unique

SKILL_DESCRIPTION = "Registered skill name (see `shelfbot skills`)."
ON_FAILURE = ("set_down_and_abort", "abort_job", "continue")
ON_FAILURE_DESCRIPTION = (
    "What a failure here does: set_down_and_abort (a held product goes back down, the job "
    "fails), abort_job (the job fails where it stands, a held product stays held and nothing "
    "more runs), continue (recorded, the next step runs)."
)


def _on_failure() -> Any:
    return Field(default="set_down_and_abort", description=ON_FAILURE_DESCRIPTION)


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
    on_failure: Literal[ON_FAILURE] = _on_failure()


class Fallback(StrictModel):
    """Alternatives tried in order until one succeeds (e.g. push, or skip with a reason)."""

    name: Name = Field(description="Step name, unique in the pipeline; shown in reports.")
    fallback: list[Stage] = Field(min_length=2, description="The alternatives, in order.")
    on_failure: Literal[ON_FAILURE] = _on_failure()


class Retry(StrictModel):
    """Stages run again from the first after a failure, up to `attempts` times."""

    name: Name = Field(description="Step name, unique in the pipeline; shown in reports.")
    retry: list[Stage] = Field(min_length=1, description="The stages, in order.")
    attempts: int = Field(ge=2, le=10, description="Runs at most, the first included.")
    on_failure: Literal[ON_FAILURE] = _on_failure()


def step_kind(value: Any) -> str:
    """'fallback', 'retry' or 'stage': which step `value` (a mapping or a model) is."""
    for kind in ("fallback", "retry"):
        if (kind in value) if isinstance(value, dict) else hasattr(value, kind):
            return kind
    return "stage"


def _steps(stage: Any, fallback: Any, retry: Any) -> Any:
    """The step union of these three models, told apart by their `fallback:` / `retry:` key."""
    members = (Annotated[stage, Tag("stage")], Annotated[fallback, Tag("fallback")])
    return Annotated[
        Union[(*members, Annotated[retry, Tag("retry")])],  # noqa: UP007
        Discriminator(step_kind),
    ]


Step = Stage | Fallback | Retry
STEPS_DESCRIPTION = "Steps in execution order: stages, fallbacks, retries."


def _keyed_steps(schema: dict[str, Any]) -> None:
    """The steps' JSON Schema chosen by key (if/then/else), not a oneOf of the three: an editor
    then reports a stage's own errors, not also why it is no fallback or retry."""
    stage, fallback, retry = schema["items"]["oneOf"]
    by_retry = {"if": {"required": ["retry"]}, "then": retry, "else": stage}
    schema["items"] = {"if": {"required": ["fallback"]}, "then": fallback, "else": by_retry}


def _steps_field() -> Any:
    return Field(min_length=1, description=STEPS_DESCRIPTION, json_schema_extra=_keyed_steps)


def step_names(steps: Sequence[Step]) -> list[str]:
    """Every step's name, containers and the stages in them."""
    out = []
    for step in steps:
        out.append(step.name)
        inner = getattr(step, "fallback", None) or getattr(step, "retry", None) or []
        out += [s.name for s in inner]
    return out


class PipelineConfig(StrictModel):
    """A pipeline: one YAML file, usually in tasks/pipelines/."""

    kind: Literal["pipeline"] = Field(description="Always 'pipeline'.")
    name: Name = Field(description="Pipeline name.")
    stages: list[_steps(Stage, Fallback, Retry)] = _steps_field()  # type: ignore[valid-type]

    @field_validator("stages")
    @classmethod
    def _unique_stages(cls, steps: list) -> list:
        require_unique(step_names(steps), "stage")
        return steps

    def located_stages(self) -> list[tuple[tuple[str | int, ...], Stage]]:
        """Every stage, containers opened, with its data path: ("stages", i) for a step,
        ("stages", i, "fallback" or "retry", j) for a stage in a container."""
        out: list[tuple[tuple[str | int, ...], Stage]] = []
        for i, step in enumerate(self.stages):
            kind = step_kind(step)
            inner = [] if kind == "stage" else getattr(step, kind)
            out += [(("stages", i, kind, j), s) for j, s in enumerate(inner)]
            out += [] if inner else [(("stages", i), step)]
        return out

    @property
    def flat_stages(self) -> tuple[Stage, ...]:
        """Every stage in order, containers opened."""
        return tuple(s for _, s in self.located_stages())

    @property
    def requests(self) -> tuple[PlanRequestConfig, ...]:
        """The planned requests in stage order; the chain of 4.5 (R1..R5) when none is declared."""
        declared = tuple(getattr(s, "plan", None) for s in self.stages)
        return tuple(p for p in declared if p is not None) or PICK_AND_PLACE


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
    fallback = create_model(
        "Fallback",
        __base__=Fallback,
        __doc__=Fallback.__doc__,
        fallback=(list[member], Fallback.model_fields["fallback"]),
    )
    retry = create_model(
        "Retry",
        __base__=Retry,
        __doc__=Retry.__doc__,
        retry=(list[member], Retry.model_fields["retry"]),
    )
    pipeline: type[PipelineConfig] = create_model(
        "PipelineConfig",
        __base__=PipelineConfig,
        __doc__=PipelineConfig.__doc__,
        stages=(list[_steps(member, fallback, retry)], _steps_field()),
    )
    return pipeline
