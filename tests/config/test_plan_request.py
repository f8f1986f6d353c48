"""The chain of planned requests a pipeline declares: what the planner can chain, and the
shipped pipeline declaring exactly the chain R1..R5 of 4.5."""

from __future__ import annotations

from pathlib import Path

from runner.config import ConfigLoader
from runner.config.plan_request import PICK_AND_PLACE, PlanRequestConfig, chain_problems
from runner.planning.plan_request import PICK_AND_PLACE_CHAIN, plan_requests
from runner.registry import SkillRegistry

REPO = Path(__file__).resolve().parents[2]


def request(name: str, motion: str, to: str, **options: bool) -> PlanRequestConfig:
    return PlanRequestConfig(name=name, motion=motion, to=to, **options)


def test_the_4_5_chain_chains() -> None:
    assert chain_problems(PICK_AND_PLACE) == []


def test_the_shipped_pipeline_declares_the_4_5_chain_stage_by_stage() -> None:
    loaded = ConfigLoader(SkillRegistry.default()).load_task(REPO / "tasks" / "refill.yaml")
    assert plan_requests(loaded.pipeline.requests) == PICK_AND_PLACE_CHAIN
    assert [s.name for s in loaded.pipeline.stages if s.plan] == [
        "to_pregrasp",
        "approach",
        "lift",
        "to_preplace",
        "place",
    ]


def test_a_held_motion_before_the_grasp_names_the_request_and_why() -> None:
    problems = chain_problems([request("R1", "free", "pregrasp"), request("up", "held", "lift")])
    assert [(p.index, p.field) for p in problems] == [(1, "to")]
    assert "nothing is held yet" in problems[0].message


def test_a_free_motion_after_the_grasp_and_a_goal_out_of_order_are_refused() -> None:
    chain = [
        request("R2", "free", "grasp"),
        request("back", "free", "pregrasp"),
        request("R3", "held", "lift"),
    ]
    problems = chain_problems(chain)
    assert [(p.index, p.field) for p in problems] == [(1, "to")]
    assert "the product is held" in problems[0].message


def test_a_motion_to_a_goal_it_cannot_reach_lists_those_it_can() -> None:
    (problem,) = chain_problems([request("R1", "pivot_aware", "pregrasp")])
    assert problem.field == "to" and "preplace, place" in problem.message


def test_nothing_is_planned_after_the_place_and_names_are_unique() -> None:
    chain = [
        request("R2", "free", "grasp"),
        request("R5", "pivot_aware", "place"),
        request("R5", "pivot_aware", "preplace"),
    ]
    problems = chain_problems(chain)
    assert [(p.index, p.field) for p in problems] == [(2, "name"), (2, "to")]
    assert "after the place" in problems[1].message


def test_options_that_do_not_fit_their_request_are_refused() -> None:
    chain = [
        request("R1", "free", "grasp", spread_check=True, replan_previous=True),
        request("R3", "held", "lift", defer_vertical_pivot=True),
    ]
    fields = [p.field for p in chain_problems(chain)]
    assert fields == ["spread_check", "replan_previous", "defer_vertical_pivot"]
