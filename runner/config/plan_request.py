"""What a pipeline stage needs planned (4.5): a motion request and the rules of its chain.

A moving stage declares `plan: {name, motion, to, ...}`; the task planner plans the pipeline's
requests in stage order, each from where the one before ended, for every grasp candidate. The
chain starts at home with the fingers open: free motions come before the grasp, held and
pivot-aware motions after it, and nothing is planned after the place (the release, retreat and
homing are not planned requests). `chain_problems` says where a pipeline breaks those rules.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Literal, NamedTuple

from pydantic import Field

from runner.config.types import Name, StrictModel

MOTIONS = ("free", "held", "pivot_aware", "vertical_object")
GOALS = ("pregrasp", "grasp", "lift", "preplace", "place")  # in the order of the chain (4.5)
GOALS_OF = {  # which goals each motion can reach
    "free": ("pregrasp", "grasp"),
    "held": ("lift",),
    "pivot_aware": ("preplace", "place"),
    "vertical_object": ("preplace", "place"),
}


class PlanRequestConfig(StrictModel):
    """One planned request R_i of the chain (4.5): a motion to a named goal, its options."""

    name: Name = Field(
        description="Request name, unique in the pipeline (R1..R5 in 4.5); stages name it in "
        "`request:`."
    )
    motion: Literal[MOTIONS] = Field(
        description="free: standard plan, fingers open (no product held); held: standard plan "
        "with the product held, pivot fixed (forced slipping avoidance); pivot_aware: Algorithm 1, "
        "pivoting in the fingers where that helps (4.2); vertical_object: the planner of 4.1, the "
        "product hanging vertical all the way, pivoting where the virtual joint turns faster "
        "than 0.01 rad/s."
    )
    to: Literal[GOALS] = Field(
        description="Goal: the grasp's pre-grasp or grasp at the pick pose, the lift above it "
        "(gripper goals), the pre-place or the place at the job's target (object goals)."
    )
    clearance: bool = Field(
        default=False, description="Keep the task's transfer clearance from the cell (4.5)."
    )
    spread_check: bool = Field(
        default=False,
        description="Pre-grasp only: when the nearest plan lacks joint margin over the pose "
        "spread, re-plan to a pre-grasp configuration whose approach and lift hold up to it.",
    )
    retreat_check: bool = Field(
        default=False,
        description="Place only: end where the opened gripper can back out to the pre-place.",
    )
    defer_vertical_pivot: bool = Field(
        default=False,
        description="pivot_aware only: a vertical-object pivot is left to the next request "
        "(this one is then planned with the grasp fixed).",
    )
    replan_previous: bool = Field(
        default=False,
        description="When this request fails, plan the one before again with fresh seeds "
        "(up to the planner's attempts) before the grasp is given up.",
    )


class ChainProblem(NamedTuple):
    """Why request `index` of a chain cannot be planned: the field at fault and the message."""

    index: int
    field: str
    message: str


def _goal_problem(r: PlanRequestConfig, before: Sequence[PlanRequestConfig]) -> str:
    """Why `r` cannot follow `before` in the chain, or ''."""
    if r.to not in GOALS_OF[r.motion]:
        reaches = ", ".join(GOALS_OF[r.motion])
        return f"a {r.motion} motion cannot go to the {r.to}; it reaches: {reaches}"
    holding = any(b.to == "grasp" for b in before)
    if before and before[-1].to == "place":
        return f"nothing is planned after the place (request {before[-1].name!r})"
    if r.motion == "free" and holding:
        return "a free motion after the grasp: the product is held from there on"
    if r.motion != "free" and not holding:
        return f"a {r.motion} motion before any request to the grasp: nothing is held yet"
    last = max((GOALS.index(b.to) for b in before), default=-1)
    if GOALS.index(r.to) <= last:
        return f"the {r.to} comes before the {GOALS[last]} in the chain ({', '.join(GOALS)})"
    return ""


def _option_problems(i: int, r: PlanRequestConfig, after: Sequence[PlanRequestConfig]) -> list:
    """Options of `r` that do not fit its motion, goal or place in the chain."""
    out = []
    if r.spread_check and r.to != "pregrasp":
        out.append(ChainProblem(i, "spread_check", "only a request to the pregrasp checks it"))
    if r.retreat_check and r.to != "place":
        out.append(ChainProblem(i, "retreat_check", "only a request to the place checks it"))
    if r.defer_vertical_pivot and (not after or after[0].motion != "pivot_aware"):
        message = "needs a pivot_aware request next to take the pivot over"
        out.append(ChainProblem(i, "defer_vertical_pivot", message))
    if r.replan_previous and i == 0:
        out.append(ChainProblem(i, "replan_previous", "the first request has none before it"))
    return out


def chain_problems(requests: Sequence[PlanRequestConfig]) -> list[ChainProblem]:
    """Every reason the planner cannot chain `requests` start to goal, in order."""
    out: list[ChainProblem] = []
    names = [r.name for r in requests]
    for i, r in enumerate(requests):
        if r.name in names[:i]:
            out.append(ChainProblem(i, "name", f"request {r.name!r} is declared twice"))
        goal = _goal_problem(r, requests[:i])
        if goal:
            out.append(ChainProblem(i, "to", goal))
        out += _option_problems(i, r, requests[i + 1 :])
    return out


def _request(name: str, motion: str, to: str, **options: bool) -> PlanRequestConfig:
    return PlanRequestConfig(name=name, motion=motion, to=to, **options)


# The chain of 4.5, planned for a pipeline that declares no request (and as pick_and_place does).
PICK_AND_PLACE = (
    _request("R1", "free", "pregrasp", clearance=True, spread_check=True),
    _request("R2", "free", "grasp"),
    _request("R3", "held", "lift"),
    _request("R4", "pivot_aware", "preplace", clearance=True, defer_vertical_pivot=True),
    _request("R5", "pivot_aware", "place", retreat_check=True, replan_previous=True),
)
