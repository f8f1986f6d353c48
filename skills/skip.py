"""A stage that moves nothing and says why: the last alternative of a `fallback`."""

from __future__ import annotations

from runner.api import StageContext, StageResult, StageSkill, skill
from skills.catalog import SkipParams


@skill("skip")
class Skip(StageSkill):
    """Do nothing and say why (the last alternative of a fallback).

    The report gives the reason (e.g. no push: the hand cannot get low enough)."""

    Params = SkipParams

    def run(self, ctx: StageContext) -> StageResult:
        """Nothing commanded; the reason is the stage's summary."""
        return StageResult(f"skipped: {ctx.params.reason}", {"reason": ctx.params.reason})
