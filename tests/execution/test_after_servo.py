"""The after-servo re-plan predicts the chain of 4.5 (R2 to the grasp, R3 to the lift, R4 to the
pre-place); a pipeline that declares another chain is executed as planned, and says so."""

from __future__ import annotations

from types import SimpleNamespace

from runner.execution.after_servo import continue_after_servo, predictable
from runner.planning.task_plan import RequestResult


def chain(*requests: tuple[str, str, str]) -> SimpleNamespace:
    """A job's context as the re-plan reads it first: the chosen chain's requests and a metric."""
    results = [
        RequestResult(name, (), "standard", 0.0, motion, goal) for name, motion, goal in requests
    ]
    ctx = SimpleNamespace(plan=SimpleNamespace(requests=results), metrics={})
    ctx.add_metric = lambda name, value: ctx.metrics.setdefault(name, []).append(value)
    return ctx


PICK_AND_PLACE = (
    ("R1", "free", "pregrasp"),
    ("R2", "free", "grasp"),
    ("R3", "held", "lift"),
    ("R4", "pivot_aware", "preplace"),
    ("R5", "pivot_aware", "place"),
)


def test_the_chain_of_4_5_is_predicted():
    assert predictable(chain(*PICK_AND_PLACE))


def test_a_chain_without_a_pre_place_or_with_other_names_is_executed_as_planned():
    vertical = (*PICK_AND_PLACE[:3], ("RV", "vertical_object", "place"))
    renamed = [("in" if n == "R2" else n, m, g) for n, m, g in PICK_AND_PLACE]
    for requests in (vertical, renamed):
        ctx = chain(*requests)
        assert not predictable(ctx)
        assert continue_after_servo(ctx, None, None) is None
        assert ctx.metrics["after_servo"][0]["holds"] is None
