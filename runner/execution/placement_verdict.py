"""The verdict on a released or pushed product, from what a cell can observe (PlacementObservation).

A job's target may ask for a tilt (4.4.3: P_B placed slightly tilted between stocked neighbours).
The tilt is how the hand lets go; where the product then rests is physics: rocked back upright,
leaning on a neighbour or the back wall, or fallen. Both an upright rest and a lean within
TILT_TOLERANCE of the requested tilt are what was asked for; a fall, or any other angle, is not.
The same functions judge the camera's observation and (beside it, for the report) the truth.
"""

from __future__ import annotations

from runner.execution.exceptions import JobFailure, PlacedOffFacingFailure, PlacedTiltedFailure
from runner.execution.placement_observation import (
    FALLEN,
    HELD,
    UNSEEN,
    PlacementObservation,
    TargetArea,
)

TILT_TOLERANCE = 0.1  # resting tilt [rad] accepted off upright or off the requested lean (~6 deg)


def where(area: TargetArea) -> str:
    """The target in words: its facing, or "the desk top"."""
    return area.facing or "the desk top"


def not_placed_failure(
    seen: PlacementObservation, area: TargetArea, now: float
) -> JobFailure | None:
    """PlacedOffFacing when the fingers still hold the product or the camera cannot find it."""
    if seen.state == HELD:
        return PlacedOffFacingFailure(
            "the product is still in the fingers after they opened", now, seen
        )
    if seen.state == UNSEEN:
        return PlacedOffFacingFailure(f"the camera sees no product at {where(area)}", now, seen)
    return None


def tilt_failure(
    seen: PlacementObservation, area: TargetArea, now: float, tolerance: float = TILT_TOLERANCE
) -> PlacedTiltedFailure | None:
    """PlacedTilted unless the product rests upright or leans within `tolerance` [rad] of the
    asked tilt."""
    asked = abs(area.asked_tilt)
    if seen.state == FALLEN:
        return PlacedTiltedFailure(f"fell over (resting tilt {seen.tilt:.2f} rad)", now, seen)
    if seen.tilt <= tolerance or abs(seen.tilt - asked) <= tolerance:
        return None
    return PlacedTiltedFailure(
        f"rests {seen.state} at {seen.tilt:.2f} rad, asked {asked:.2f} rad", now, seen
    )


def placement_failure(
    seen: PlacementObservation, area: TargetArea, now: float
) -> JobFailure | None:
    """PlacedTilted / PlacedOffFacing unless the product rests as asked (upright or leaning) at
    its target."""
    failure = not_placed_failure(seen, area, now) or tilt_failure(seen, area, now)
    if failure is None and not seen.in_target:
        failure = PlacedOffFacingFailure(
            f"came to rest {seen.distance:.3f} m from the centre of {where(area)}", now, seen
        )
    return failure


def push_failure(seen: PlacementObservation, area: TargetArea, now: float) -> JobFailure | None:
    """After the push: PlacedTilted if it tipped the product, PlacedOffFacing if it left the facing
    (deeper in it is the point of the push; the facing's slot is wider than the placement
    tolerance)."""
    failure = not_placed_failure(seen, area, now) or tilt_failure(seen, area, now)
    if failure is None and not seen.in_area:
        failure = PlacedOffFacingFailure(f"pushed out of {where(area)}", now, seen)
    return failure


def verdict(failure: JobFailure | None) -> str:
    """The failure kind, "success" when there is none."""
    return "success" if failure is None else failure.kind
