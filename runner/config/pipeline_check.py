"""A pipeline's chain of planned requests checked at its lines: can the planner chain it, does
every stage that executes a request name one the pipeline plans. A request is declared on a
stage of the sequence, not in a fallback or retry (a stage there may not run, or run twice)."""

from __future__ import annotations

from runner.config.exceptions import ConfigIssue
from runner.config.pipeline import PipelineConfig, Stage
from runner.config.plan_request import chain_problems
from runner.config.yaml_source import YamlSource

CHAIN = "pipeline.unchainable"  # the planner cannot chain the declared requests
CONTAINED = "pipeline.contained_plan"  # a request declared inside a fallback or retry
UNPLANNED = "ref.unplanned_request"  # a stage executes a request no stage plans
LATER = "ref.later_request"  # a stage executes a request planned only by a later stage


def _planning(pipeline: PipelineConfig) -> list[tuple[int, Stage]]:
    """(step index, stage) of the steps of the sequence that declare a request."""
    return [
        (i, s) for i, s in enumerate(pipeline.stages) if isinstance(s, Stage) and s.plan is not None
    ]


def _declared_at(pipeline: PipelineConfig) -> dict[str, int]:
    """Request name -> index of the step declaring it (every step, 0, for the default chain)."""
    declared = {s.plan.name: i for i, s in _planning(pipeline) if s.plan is not None}
    return declared or {r.name: 0 for r in pipeline.requests}


def chain_issues(src: YamlSource, pipeline: PipelineConfig) -> list[ConfigIssue]:
    """Why the planner cannot chain the requests the stages declare, at each `plan:` field."""
    planning = _planning(pipeline)
    requests = [s.plan for _, s in planning if s.plan is not None]
    return [
        src.issue(("stages", planning[p.index][0], "plan", p.field), p.message, rule=CHAIN)
        for p in chain_problems(requests)
    ]


def contained_plan_issues(src: YamlSource, pipeline: PipelineConfig) -> list[ConfigIssue]:
    """Stages in a fallback or retry that declare a request."""
    message = (
        "a stage in a fallback or retry cannot declare a planned request; "
        "declare it on a stage of the sequence"
    )
    return [
        src.issue((*at, "plan"), message, rule=CONTAINED)
        for at, s in pipeline.located_stages()
        if len(at) > 2 and s.plan is not None
    ]


def reference_issues(src: YamlSource, pipeline: PipelineConfig) -> list[ConfigIssue]:
    """Stages naming in `request:` a request the pipeline does not plan (or plans only later)."""
    declared = _declared_at(pipeline)
    out = []
    for at, stage in pipeline.located_stages():
        name = stage.params.get("request")
        if not isinstance(name, str):
            continue
        if name not in declared:
            valid = ", ".join(declared)
            message = f"request {name!r} is not planned by this pipeline; it plans: {valid}"
            out.append(src.issue((*at, "params", "request"), message, rule=UNPLANNED))
        elif declared[name] > int(at[1]):
            later = pipeline.stages[declared[name]].name
            message = f"request {name!r} is planned only by the later stage {later!r}"
            out.append(src.issue((*at, "params", "request"), message, rule=LATER))
    return out


def pipeline_issues(src: YamlSource, pipeline: PipelineConfig) -> list[ConfigIssue]:
    """Every chain and reference issue of a pipeline."""
    return (
        chain_issues(src, pipeline)
        + contained_plan_issues(src, pipeline)
        + reference_issues(src, pipeline)
    )
