"""Where a released product came to rest, as the backend reported it ("place" events)."""

from __future__ import annotations

from runner.backends.base import BackendEvent
from runner.config.task import Target
from runner.execution.exceptions import JobFailure, PlacedOffFacingFailure, PlacedTiltedFailure


def facing_name(target: Target) -> str | None:
    """'shelf/layer/facing' of a shelf target (the backend's facing names), None for a desk top."""
    if target.layer is None or target.facing is None:
        return None
    return f"{target.fixture}/{target.layer}/{target.facing}"


def last_placement(events: list[BackendEvent], since: float) -> dict:
    """Data of the last "place" event at or after `since` [s] ({} when there is none)."""
    placed = [e for e in events if e.kind == "place" and e.time >= since - 1e-9]
    if not placed:
        return {}
    data = dict(placed[-1].data)
    return {k: (float(v) if isinstance(v, (int, float)) and not isinstance(v, bool) else v) for k, v in data.items()}


def _number(placement: dict, key: str) -> float:
    """A reported number, NaN when the scene had none (e.g. no facing near the product)."""
    value = placement.get(key)
    return float(value) if isinstance(value, (int, float)) else float("nan")


def placement_failure(target: Target, placement: dict, now: float) -> JobFailure | None:
    """PlacedTilted / PlacedOffFacing unless the product stands upright in the target's facing."""
    facing = facing_name(target)
    if not placement:
        return PlacedOffFacingFailure("no placement was reported after opening the fingers", now)
    if not placement.get("upright", False):
        return PlacedTiltedFailure(f"tilted by {_number(placement, 'tilt'):.2f} rad", now, **placement)
    if facing is not None and (placement.get("facing") != facing or not placement.get("on_facing", False)):
        return PlacedOffFacingFailure(f"came to rest {_number(placement, 'offset'):.3f} m from the centre "
                                      f"of {facing} (nearest facing {placement.get('facing')})", now, **placement)
    return None
