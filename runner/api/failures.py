"""The named failures a stage raises to end its job, and the placement verdicts it judges by.

A `JobFailure` (kind, message, backend time, data) ends the job with that named failure; any
other `ShelfbotError` ends it as "execution_error" (or its own `kind`). Re-exports of
runner.execution; a skill imports them from here.
"""

from runner.execution.exceptions import GraspFailure, JobFailure, PlanStartError
from runner.execution.placement import last_placement, last_push, placement_failure, push_failure

__all__ = ["GraspFailure", "JobFailure", "PlanStartError", "last_placement", "last_push",
           "placement_failure", "push_failure"]
