"""A pipeline's chain of planned requests checked at its lines: can the planner chain it, does
every stage that executes a request name one the pipeline plans."""

from __future__ import annotations

from runner.config.exceptions import ConfigIssue
from runner.config.pipeline import PipelineConfig
from runner.config.plan_request import chain_problems
from runner.config.yaml_source import YamlSource


def _declared_at(pipeline: PipelineConfig) -> dict[str, int]:
    """Request name -> index of the stage declaring it (every stage, 0, for the default chain)."""
    declared = {s.plan.name: i for i, s in enumerate(pipeline.stages) if s.plan is not None}
    return declared or {r.name: 0 for r in pipeline.requests}


def chain_issues(src: YamlSource, pipeline: PipelineConfig) -> list[ConfigIssue]:
    """Why the planner cannot chain the requests the stages declare, at each `plan:` field."""
    planning = [i for i, s in enumerate(pipeline.stages) if s.plan is not None]
    return [
        src.issue(("stages", planning[p.index], "plan", p.field), p.message)
        for p in chain_problems([pipeline.stages[i].plan for i in planning])  # type: ignore[misc]
    ]


def reference_issues(src: YamlSource, pipeline: PipelineConfig) -> list[ConfigIssue]:
    """Stages naming in `request:` a request the pipeline does not plan (or plans only later)."""
    declared = _declared_at(pipeline)
    out = []
    for i, stage in enumerate(pipeline.stages):
        name = stage.params.get("request")
        if not isinstance(name, str):
            continue
        if name not in declared:
            valid = ", ".join(declared)
            message = f"request {name!r} is not planned by this pipeline; it plans: {valid}"
            out.append(src.issue(("stages", i, "params", "request"), message))
        elif declared[name] > i:
            later = pipeline.stages[declared[name]].name
            message = f"request {name!r} is planned only by the later stage {later!r}"
            out.append(src.issue(("stages", i, "params", "request"), message))
    return out


def pipeline_issues(src: YamlSource, pipeline: PipelineConfig) -> list[ConfigIssue]:
    """Every chain and reference issue of a pipeline whose stages are otherwise valid."""
    return chain_issues(src, pipeline) + reference_issues(src, pipeline)
