"""One placement inspection of a job as the report keeps it: the camera's verdict, the truth beside.

A stage that looks at a placed product (release, push) records an Inspection on the stage context:
what the camera saw and its verdict. After the stage the executor asks a backend with the
GroundTruth capability where the product really is and judges that the same way, for the report
only (`verdict_matches_truth`); the job's outcome is the camera's verdict.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

from runner.api.ground_truth import GroundTruth, TrueRest
from runner.execution.placement_observation import (
    HELD,
    PlacementObservation,
    TargetArea,
    not_resting,
    observed,
)
from runner.execution.placement_verdict import placement_failure, push_failure, verdict
from runner.strict_json import Undefined

PLACE, PUSH = "place", "push"
TRUTH = "ground_truth"


@dataclass(frozen=True)
class Inspection:
    """What stage `stage` saw of product instance `product` after a PLACE or a PUSH at `area`:
    the camera's observation and verdict ("success" or a failure kind), then the truth's."""

    stage: str
    kind: str
    product: str
    area: TargetArea
    camera: PlacementObservation
    verdict: str
    truth: PlacementObservation | None = None
    rest: TrueRest | None = None
    truth_verdict: str | None = None

    @property
    def matches_truth(self) -> bool | None:
        """The camera's verdict is the truth's (None without a ground truth)."""
        return None if self.truth_verdict is None else self.truth_verdict == self.verdict

    def to_dict(self) -> dict:
        """JSON-ready: the camera's placement, the ground truth beside it, and their differences."""
        truth = None if self.truth is None else {**self.truth.to_dict(), **_sim_words(self.rest)}
        return {
            "stage": self.stage,
            "kind": self.kind,
            "placement": self.camera.to_dict(),
            "verdict": self.verdict,
            "ground_truth": truth,
            "truth_verdict": self.truth_verdict,
            "verdict_matches_truth": self.matches_truth,
            **estimate_errors(self.camera, self.truth),
        }


def _sim_words(rest: TrueRest | None) -> dict:
    """The backend's own words for the rest (support, state, what it leans on)."""
    if rest is None:
        return {}
    return {"support": rest.support, "backend_state": rest.state, "leaning_on": rest.leaning_on}


def estimate_errors(camera: PlacementObservation, truth: PlacementObservation | None) -> dict:
    """position_error [m] (horizontal, of the origin) and tilt_error [rad] of the camera against the
    truth; Undefined where either has no pose."""
    if truth is None or camera.T_world_object is None or truth.T_world_object is None:
        why = Undefined("no ground truth" if truth is None else "no pose to compare")
        return {"position_error": why, "tilt_error": why}
    d = camera.T_world_object[:2, 3] - truth.T_world_object[:2, 3]
    return {
        "position_error": round(float(math.hypot(*d)), 5),
        "tilt_error": round(abs(camera.tilt - truth.tilt), 5),
    }


JUDGES = {PLACE: placement_failure, PUSH: push_failure}  # kind: (seen, area, time) -> failure


def judged(kind: str, seen: PlacementObservation, area: TargetArea) -> str:
    """The verdict on an observation of a PLACE or a PUSH."""
    return verdict(JUDGES[kind](seen, area, 0.0))


def with_truth(
    inspection: Inspection, truth: GroundTruth, before: PlacementObservation | None
) -> Inspection:
    """The inspection with the truth beside it; `before`: the truth of the view before a push."""
    rest, area = truth.true_rest(inspection.product), inspection.area
    seen = (
        not_resting(TRUTH, HELD)
        if rest.held
        else observed(TRUTH, rest.T_world_object, area, before=before)
    )
    return dataclasses.replace(
        inspection, truth=seen, rest=rest, truth_verdict=judged(inspection.kind, seen, area)
    )


def record_truth(inspections: list[Inspection], truth: GroundTruth | None) -> None:
    """Fill in the truth of inspections that have none yet (in place; not without GroundTruth)."""
    if truth is None:
        return
    for i, inspection in enumerate(inspections):
        if inspection.truth is None:
            placed = [
                p.truth
                for p in inspections[:i]
                if p.kind == PLACE and p.product == inspection.product
            ]
            before = placed[-1] if inspection.kind == PUSH and placed else None
            inspections[i] = with_truth(inspection, truth, before)


def truth_summary(inspections: list[Inspection]) -> bool | None:
    """Every inspected verdict matches the truth (None when none had a truth to compare with)."""
    matches = [i.matches_truth for i in inspections if i.matches_truth is not None]
    return all(matches) if matches else None
