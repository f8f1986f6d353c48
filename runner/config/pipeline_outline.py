"""A pipeline's structure as the dry run reports and records it: each step, what it plans and
executes, its containers' alternatives and what a failure does."""

from __future__ import annotations

from runner.config.pipeline import Fallback, PipelineConfig, Retry, Stage, Step


def _stage(stage: Stage) -> dict:
    """One stage: its skill, the request it plans and the one it executes, its `on_failure`."""
    out: dict = {"name": stage.name, "kind": "stage", "skill": stage.skill}
    if stage.plan is not None:
        out["plans"] = stage.plan.model_dump()
    if isinstance(stage.params.get("request"), str):
        out["executes"] = stage.params["request"]
    return {**out, "on_failure": stage.on_failure}


def step_outline(step: Step) -> dict:
    """One step, JSON-ready; a container with its stages (a fallback's alternatives in order)."""
    if isinstance(step, Fallback):
        inner = {"alternatives": [_stage(s) for s in step.fallback]}
        return {"name": step.name, "kind": "fallback", **inner, "on_failure": step.on_failure}
    if isinstance(step, Retry):
        inner = {"stages": [_stage(s) for s in step.retry], "attempts": step.attempts}
        return {"name": step.name, "kind": "retry", **inner, "on_failure": step.on_failure}
    return _stage(step)


def outline(pipeline: PipelineConfig) -> dict:
    """The pipeline: its name, steps and the chain of requests the planner plans for it."""
    return {
        "name": pipeline.name,
        "steps": [step_outline(s) for s in pipeline.stages],
        "requests": [r.name for r in pipeline.requests],
    }


def _stage_words(stage: Stage) -> str:
    words = f"{stage.name} ({stage.skill})"
    if stage.plan is not None:
        p = stage.plan
        words += f" plans {p.name}: {p.motion} to the {p.to}"
    return words


def _failure_words(step: Step) -> str:
    return "" if step.on_failure == "set_down_and_abort" else f"; on failure: {step.on_failure}"


def outline_lines(pipeline: PipelineConfig) -> list[str]:
    """The pipeline for a person, one line a step."""
    lines = [f"pipeline {pipeline.name}: plans {', '.join(r.name for r in pipeline.requests)}"]
    for step in pipeline.stages:
        if isinstance(step, Fallback):
            tried = " or else ".join(_stage_words(s) for s in step.fallback)
            words = f"{step.name}: fallback, the first that succeeds of {tried}"
        elif isinstance(step, Retry):
            runs = ", ".join(_stage_words(s) for s in step.retry)
            words = f"{step.name}: retry up to {step.attempts} times {runs}"
        else:
            words = _stage_words(step)
        lines.append(f"  {words}{_failure_words(step)}")
    return lines
