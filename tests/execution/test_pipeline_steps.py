"""The pipeline's containers decide what runs: a fallback's alternatives in order, a retry's
attempts, `on_failure` of the step that failed; every decision logged with why the others lost."""

from __future__ import annotations

import pytest

from runner.config.pipeline import PipelineConfig
from runner.execution.exceptions import GraspFailure, ServoNotConvergedFailure
from runner.execution.pipeline_steps import ABORT_JOB, StepLog, StepRunner


def pipeline(*steps: dict) -> PipelineConfig:
    return PipelineConfig.model_validate({"kind": "pipeline", "name": "p", "stages": list(steps)})


def stage(name: str, **extra: object) -> dict:
    return {"name": name, "skill": "skip", "params": {"reason": "test"}, **extra}


class Script:
    """Runs stages by name: each fails the times it is told to, then succeeds; records the order."""

    def __init__(self, **failures: int) -> None:
        self.failures, self.ran = dict(failures), []

    def __call__(self, s) -> None:
        self.ran.append(s.name)
        if self.failures.get(s.name, 0) > 0:
            self.failures[s.name] -= 1
            raise GraspFailure(f"{s.name} slipped", time=1.0)


def run(p: PipelineConfig, script: Script) -> StepLog:
    log = StepLog()
    StepRunner(script, log).run(p.stages)
    return log


def test_a_fallback_stops_at_the_first_alternative_that_succeeds_and_says_why_others_lost():
    p = pipeline(
        stage("a"), {"name": "f", "fallback": [stage("push"), stage("skip"), stage("never")]}
    )
    script = Script(push=1)
    log = run(p, script)
    assert script.ran == ["a", "push", "skip"]
    (decision,) = log.decisions
    assert decision.step == "f" and decision.kind == "fallback" and decision.chosen == "skip"
    assert decision.rejected == (("push", "grasp_failed at t = 1.00 s: push slipped"),)


def test_a_retry_runs_its_stages_again_from_the_first_until_one_attempt_succeeds():
    p = pipeline({"name": "r", "attempts": 3, "retry": [stage("move"), stage("servo")]})
    script = Script(servo=2)
    log = run(p, script)
    assert script.ran == ["move", "servo"] * 3
    assert log.decisions[0].chosen == "attempt 3" and len(log.decisions[0].rejected) == 2


def test_a_retry_out_of_attempts_fails_the_job_with_the_last_failure_and_its_on_failure():
    p = pipeline(
        {"name": "r", "attempts": 2, "retry": [stage("servo")], "on_failure": "abort_job"},
        stage("after"),
    )
    log = StepLog()
    with pytest.raises(GraspFailure):
        StepRunner(Script(servo=5), log).run(p.stages)
    assert log.ended_by == ABORT_JOB and not log.sets_down
    assert log.decisions[0].chosen is None and len(log.decisions[0].rejected) == 2


def test_a_failure_that_continues_is_recorded_and_the_sequence_goes_on():
    p = pipeline(stage("push", on_failure="continue"), stage("after"))
    script = Script(push=1)
    log = run(p, script)
    assert script.ran == ["push", "after"]
    assert log.decisions[0].kind == "continue" and log.decisions[0].chosen is None


def test_a_failure_sets_a_held_product_down_unless_its_step_says_abort_job():
    log = StepLog()
    with pytest.raises(GraspFailure):
        StepRunner(Script(close=1), log).run(pipeline(stage("close")).stages)
    assert log.sets_down


def test_a_failure_inside_a_fallback_alternative_that_continues_does_not_try_the_next():
    p = pipeline({"name": "f", "fallback": [stage("push", on_failure="continue"), stage("skip")]})
    script = Script(push=1)
    log = run(p, script)
    assert script.ran == ["push"]
    assert [d.kind for d in log.decisions] == ["continue", "fallback"]


def test_an_error_that_is_no_shelfbot_error_is_never_swallowed():
    def interrupted(_s) -> None:
        raise KeyboardInterrupt

    p = pipeline({"name": "f", "fallback": [stage("a"), stage("b")]})
    with pytest.raises(KeyboardInterrupt):
        StepRunner(interrupted, StepLog()).run(p.stages)


def test_container_names_share_the_stage_names_and_must_be_unique():
    with pytest.raises(ValueError, match="stage"):
        pipeline(stage("a"), {"name": "f", "fallback": [stage("a"), stage("b")]})


def test_a_servo_that_did_not_converge_is_retried_like_any_named_failure():
    calls = []

    def servo(_s) -> None:
        calls.append(1)
        if len(calls) == 1:
            raise ServoNotConvergedFailure("error 3 mm over 1 mm", time=2.0)

    log = StepLog()
    StepRunner(servo, log).run(
        pipeline({"name": "r", "attempts": 2, "retry": [stage("servo")]}).stages
    )
    assert len(calls) == 2 and log.decisions[0].chosen == "attempt 2"
