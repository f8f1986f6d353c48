"""The named failures a stage raises to end its job, and the placement verdicts it judges by.

A `JobFailure` (kind, message, backend time, data) ends the job with that named failure; any
other `ShelfbotError` ends it as "execution_error" (or its own `kind`). A placement (PLACE) or a
push (PUSH) is judged from the eye-in-hand camera: `inspect` turns an RGB-D frame into a
PlacementObservation of the `TargetArea`, `JUDGES[kind]` into a failure or None, `verdict` into
its word; the stage records the `Inspection` on its context. `segments_crossing` and
`box_corners_world` are the inspection's geometry a look reuses to choose where to look from.
Re-exports of runner.execution; a skill imports them from here.
"""

from runner.execution.exceptions import GraspFailure, JobFailure, PlanStartError
from runner.execution.placement_inspection import inspect, segments_crossing
from runner.execution.placement_observation import (
    PlacementObservation,
    TargetArea,
    box_corners_world,
    target_area,
)
from runner.execution.placement_record import JUDGES, PLACE, PUSH, Inspection
from runner.execution.placement_verdict import placement_failure, push_failure, verdict

__all__ = [
    "GraspFailure",
    "JobFailure",
    "PlanStartError",
    "placement_failure",
    "push_failure",
    "verdict",
    "inspect",
    "segments_crossing",
    "box_corners_world",
    "PlacementObservation",
    "TargetArea",
    "target_area",
    "JUDGES",
    "PLACE",
    "PUSH",
    "Inspection",
]
