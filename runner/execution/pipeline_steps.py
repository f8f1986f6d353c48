"""A job's pipeline run step by step: stages, `fallback` and `retry` containers, `on_failure`.

In the sense of behaviour trees and the MoveIt Task Constructor, kept small: the pipeline is a
sequence; a `fallback` tries its alternatives in order until one succeeds; a `retry` runs its
stages again from the first after a failure, up to `attempts` times (a servo re-measures, so a
run again is its re-plan); a stage or container that fails with `on_failure: continue` is
recorded and the sequence goes on. A failure that ends the job keeps its kind; which `on_failure`
ended it (`set_down_and_abort` or `abort_job`) is kept for the executor, which sets a held
product down first or stops holding it.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

from runner.config.pipeline import Fallback, Retry, Stage, Step
from runner.exceptions import ShelfbotError

SET_DOWN_AND_ABORT = "set_down_and_abort"
ABORT_JOB = "abort_job"
CONTINUE = "continue"


@dataclass(frozen=True)
class StepDecision:
    """What a container or a continued failure decided: the step, what ran to success (None:
    nothing did), and why the others were rejected ((tried, failure message), ...)."""

    step: str
    kind: str  # "fallback", "retry" or "continue"
    chosen: str | None
    rejected: tuple[tuple[str, str], ...] = ()

    def to_dict(self) -> dict:
        """JSON-ready."""
        return {
            "step": self.step,
            "kind": self.kind,
            "chosen": self.chosen,
            "rejected": [{"tried": t, "failure": m} for t, m in self.rejected],
        }


@dataclass
class StepLog:
    """The decisions of one job's run, and the `on_failure` of the step that ended it."""

    decisions: list[StepDecision] = field(default_factory=list)
    ended_by: str = SET_DOWN_AND_ABORT

    @property
    def sets_down(self) -> bool:
        """A held product goes back down before the job fails (not after `abort_job`)."""
        return self.ended_by != ABORT_JOB


def failure_text(error: ShelfbotError) -> str:
    """A failure as a report line names it: its kind (a skill's named error has one too, else
    the error's class) and its message."""
    kind, text = getattr(error, "kind", None), str(error)
    kind = kind if isinstance(kind, str) else type(error).__name__
    return text if text.startswith(kind) else f"{kind}: {text}"


@dataclass
class StepRunner:
    """Runs steps with `run_stage` (one stage, raising its failure), deciding in `log`."""

    run_stage: Callable[[Stage], object]
    log: StepLog = field(default_factory=StepLog)

    def run(self, steps: Sequence[Step]) -> None:
        """The steps in order (a sequence)."""
        for step in steps:
            self.step(step)

    def step(self, step: Step) -> None:
        """One step under its `on_failure`."""
        try:
            self._body(step)
        except ShelfbotError as error:
            if step.on_failure != CONTINUE:
                self.log.ended_by = step.on_failure
                raise
            rejected = ((step.name, failure_text(error)),)
            self.log.decisions.append(StepDecision(step.name, CONTINUE, None, rejected))

    def _body(self, step: Step) -> None:
        if isinstance(step, Fallback):
            self._fallback(step)
        elif isinstance(step, Retry):
            self._retry(step)
        else:
            self.run_stage(step)

    def _fallback(self, step: Fallback) -> None:
        """The alternatives in order until one succeeds; all failing, the last failure."""
        rejected: list[tuple[str, str]] = []
        for alternative in step.fallback:
            try:
                self.step(alternative)
            except ShelfbotError as error:
                rejected.append((alternative.name, failure_text(error)))
                if alternative is step.fallback[-1]:
                    self._decided(step, "fallback", None, rejected)
                    raise
                continue
            self._decided(step, "fallback", alternative.name, rejected)
            return

    def _retry(self, step: Retry) -> None:
        """The stages in sequence, again from the first after a failure, `attempts` times."""
        rejected: list[tuple[str, str]] = []
        for attempt in range(1, step.attempts + 1):
            try:
                self.run(step.retry)
            except ShelfbotError as error:
                rejected.append((f"attempt {attempt}", failure_text(error)))
                if attempt == step.attempts:
                    self._decided(step, "retry", None, rejected)
                    raise
                continue
            self._decided(step, "retry", f"attempt {attempt}", rejected)
            return

    def _decided(self, step: Step, kind: str, chosen: str | None, rejected: list) -> None:
        self.log.decisions.append(StepDecision(step.name, kind, chosen, tuple(rejected)))
