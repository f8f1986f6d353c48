"""A pipeline's outline names its containers' alternatives in order and what a failure does."""

from __future__ import annotations

from runner.config.pipeline import PipelineConfig
from runner.config.pipeline_outline import outline, outline_lines


def skip(name: str) -> dict:
    return {"name": name, "skill": "skip", "params": {"reason": "r"}}


PIPELINE = PipelineConfig.model_validate(
    {
        "kind": "pipeline",
        "name": "p",
        "stages": [
            {
                "name": "to",
                "skill": "planned_move",
                "params": {"request": "R1"},
                "plan": {"name": "R1", "motion": "free", "to": "pregrasp"},
            },
            {"name": "f", "fallback": [skip("a"), skip("b")], "on_failure": "continue"},
            {"name": "r", "retry": [skip("c")], "attempts": 3, "on_failure": "abort_job"},
        ],
    }
)


def test_the_outline_keeps_a_fallbacks_alternatives_in_order_and_a_retrys_attempts():
    steps = outline(PIPELINE)["steps"]
    assert [s["kind"] for s in steps] == ["stage", "fallback", "retry"]
    assert [a["name"] for a in steps[1]["alternatives"]] == ["a", "b"]
    assert steps[2]["attempts"] == 3 and steps[2]["on_failure"] == "abort_job"
    assert steps[0]["plans"]["motion"] == "free" and steps[0]["executes"] == "R1"
    assert outline(PIPELINE)["requests"] == ["R1"]


def test_the_outline_for_a_person_says_what_each_container_does():
    lines = outline_lines(PIPELINE)
    assert lines[0] == "pipeline p: plans R1"
    assert (
        lines[2] == "  f: fallback, the first that succeeds of a (skip) or else b (skip); "
        "on failure: continue"
    )
    assert lines[3] == "  r: retry up to 3 times c (skip); on failure: abort_job"
