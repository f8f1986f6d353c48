"""Where a released or pushed product came to rest, as the backend reported it ("place", "push" events).

A job's target may ask for a tilt (4.4.3: P_B placed slightly tilted between stocked neighbours).
The tilt is how the hand lets go; where the product then rests is physics: rocked back upright,
leaning on a neighbour or the back wall, or fallen. Both an upright rest and a lean within
TILT_TOLERANCE of the requested tilt are what was asked for; a fall, or any other angle, is not.
"""

from __future__ import annotations

from runner.api.observations import BackendEvent
from runner.config.task import PlaceTarget
from runner.execution.exceptions import JobFailure, PlacedOffFacingFailure, PlacedTiltedFailure

TILT_TOLERANCE = 0.1  # resting tilt [rad] accepted off upright or off the requested lean (~6 deg)


def facing_name(target: PlaceTarget) -> str | None:
    """'shelf/layer/facing' of a shelf target (the backend's facing names), None for a desk top."""
    if target.layer is None or target.facing is None:
        return None
    return f"{target.fixture}/{target.layer}/{target.facing}"


def last_event(events: list[BackendEvent], kind: str, since: float) -> dict:
    """Data of the last `kind` event at or after `since` [s] ({} when there is none)."""
    found = [e for e in events if e.kind == kind and e.time >= since - 1e-9]
    if not found:
        return {}
    data = dict(found[-1].data)
    return {k: (float(v) if isinstance(v, (int, float)) and not isinstance(v, bool) else v) for k, v in data.items()}


def last_placement(events: list[BackendEvent], since: float) -> dict:
    """Data of the last "place" event at or after `since` [s] ({} when there is none)."""
    return last_event(events, "place", since)


def last_push(events: list[BackendEvent], since: float) -> dict:
    """Data of the last "push" event at or after `since` [s] ({} when the hand never pressed the product)."""
    return last_event(events, "push", since)


def _number(placement: dict, key: str) -> float:
    """A reported number, NaN when the scene had none (e.g. no facing near the product)."""
    value = placement.get(key)
    return float(value) if isinstance(value, (int, float)) else float("nan")


def tilt_failure(target: PlaceTarget, placement: dict, now: float,
                 tolerance: float = TILT_TOLERANCE) -> PlacedTiltedFailure | None:
    """PlacedTilted unless the product rests upright or leans within `tolerance` [rad] of the asked tilt."""
    state = placement.get("state", "upright" if placement.get("upright", False) else "fallen")
    tilt = _number(placement, "tilt")
    if state == "fallen":
        return PlacedTiltedFailure(f"fell over (resting tilt {tilt:.2f} rad)", now, **placement)
    if tilt <= tolerance or (state == "leaning" and abs(tilt - abs(target.tilt)) <= tolerance):
        return None
    return PlacedTiltedFailure(f"rests {state} at {tilt:.2f} rad, asked {abs(target.tilt):.2f} rad "
                               f"(on {placement.get('leaning_on')})", now, **placement)


def placement_failure(target: PlaceTarget, placement: dict, now: float) -> JobFailure | None:
    """PlacedTilted / PlacedOffFacing unless the product rests as asked (upright or leaning) in the target's facing."""
    facing = facing_name(target)
    if not placement:
        return PlacedOffFacingFailure("no placement was reported after opening the fingers", now)
    tilted = tilt_failure(target, placement, now)
    if tilted is not None:
        return tilted
    if facing is not None and (placement.get("facing") != facing or not placement.get("on_facing", False)):
        return PlacedOffFacingFailure(f"came to rest {_number(placement, 'offset'):.3f} m from the centre "
                                      f"of {facing} (nearest facing {placement.get('facing')})", now, **placement)
    return None


def push_failure(target: PlaceTarget, push: dict, now: float) -> JobFailure | None:
    """After the push: PlacedTilted if it tipped the product, PlacedOffFacing if it left the facing
    (deeper in it is the point of the push; the facing's slot is wider than the placement tolerance)."""
    if not push:
        return None  # never touched: nothing moved, the placement stands as judged
    tilted = tilt_failure(target, push, now)
    if tilted is not None:
        return tilted
    facing = facing_name(target)
    if facing is not None and (push.get("facing") != facing or not push.get("in_facing", False)):
        return PlacedOffFacingFailure(f"pushed out of {facing} (now nearest {push.get('facing')})", now, **push)
    return None
