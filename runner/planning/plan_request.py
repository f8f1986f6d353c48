"""A planned request of the chain (4.5) as the task planner plans it, from a pipeline's stage.

The config side (runner.config.plan_request) declares and validates the chain; this frozen copy
crosses into the planner's worker processes.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from runner.config.plan_request import PICK_AND_PLACE, PlanRequestConfig


@dataclass(frozen=True)
class PlanRequest:
    """R_i: a motion (free, held, pivot_aware) to a goal (pregrasp .. place), its options."""

    name: str
    motion: str
    goal: str
    clearance: bool = False
    spread_check: bool = False
    retreat_check: bool = False
    defer_vertical_pivot: bool = False
    replan_previous: bool = False

    @property
    def holding(self) -> bool:
        """The product is in the fingers along this request."""
        return self.motion != "free"

    @classmethod
    def from_config(cls, c: PlanRequestConfig) -> PlanRequest:
        """The planner's copy of a stage's `plan:`."""
        return cls(
            c.name,
            c.motion,
            c.to,
            c.clearance,
            c.spread_check,
            c.retreat_check,
            c.defer_vertical_pivot,
            c.replan_previous,
        )


def plan_requests(configs: Iterable[PlanRequestConfig]) -> tuple[PlanRequest, ...]:
    """The planner's chain of a pipeline's `requests`."""
    return tuple(PlanRequest.from_config(c) for c in configs)


PICK_AND_PLACE_CHAIN = plan_requests(PICK_AND_PLACE)  # R1..R5 of 4.5
