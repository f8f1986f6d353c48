"""A stage failing while the product is held sets it back down where it was picked (issue 12)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from pydantic import BaseModel, ConfigDict

from runner.api import StageContext, StageResult, StageSkill, skill
from runner.config.fixture import Box
from runner.config.pipeline import Stage
from runner.config.task import StockItem
from runner.execution.exceptions import JobFailure
from runner.execution.job_executor import ik_failure
from runner.execution.timed_cartesian_move import AT_LIMIT, InterpolationError
from runner.registry import SkillRegistry
from runner.world import World
from tests.execution.conftest import execute


def _failed(result):
    assert len(result.outcomes) == 1 and not result.success
    return result.outcomes[0]


def _upright_near_pick(outcome, loaded) -> None:
    """The product's true pose stands upright within 2 cm of its pick pose."""
    T_world_object = np.asarray(outcome.details["product_pose"])
    T_pick = loaded.task.jobs[0].pick.matrix()
    assert np.linalg.norm(T_world_object[:3, 3] - T_pick[:3, 3]) < 0.02
    assert T_world_object[2, 2] > np.cos(0.1)  # its z axis within 0.1 rad of vertical


def test_a_collision_while_placing_sets_the_product_back_down_on_the_tray(
    standing, registry, tmp_path
) -> None:
    """P_A stands in P_B's target facing at execution only: the place collides with P_B held,
    mid-move; the arm stops, plays place, to_preplace and lift backwards without swinging off
    that path, opens, and P_B stands on the tray. What is left of the offset is the product's
    creep in the fingers towards hanging (its true CoM is 4 mm off the line the controller
    believes): about 4 degrees about the grasp point, 0.15 m above the tray, ~1 cm."""
    loaded, plan = standing
    blocked = loaded.task.model_copy(
        update={
            "stock": [StockItem(product="P_A", fixture="left_shelf", layer="top", facing="center")]
        }
    )
    loaded = dataclasses.replace(loaded, task=blocked)
    result = execute(loaded, plan, tmp_path, registry)
    outcome = _failed(result)
    assert outcome.failure == "collision"
    assert outcome.details["recovery"] == "set_down", outcome.details
    assert outcome.details["drop_events"] == 0
    # Streamed from the command at once, the reversal lagged its path by 0.48 rad (joint 1).
    assert outcome.metrics["max_tracking_error"] < 0.15
    _upright_near_pick(outcome, loaded)


def test_a_lift_out_of_reach_is_named_by_its_joint_limit_and_the_product_stays_on_the_tray(
    standing, registry, tmp_path
) -> None:
    """The lift asked 1.5 m up: its IK stalls at a joint limit before anything moves (the move is
    solved whole before it streams); the held product is set down where it stands."""
    loaded, plan = standing
    planner = loaded.task.planner.model_copy(update={"lift_height": 1.5})
    loaded = dataclasses.replace(loaded, task=loaded.task.model_copy(update={"planner": planner}))
    outcome = _failed(execute(loaded, plan, tmp_path, registry))
    assert outcome.failure == "joint_limit_on_lift", outcome.line()
    details = outcome.details
    assert details["stage"] == "lift" and 0.0 < details["fraction"] < 1.0
    assert details["joint"] in loaded.cell.robot.arm_joints and 0.0 <= details["margin"] < AT_LIMIT
    assert details["target"][2] > loaded.task.jobs[0].pick.xyz[2] + 1.5  # the grasp raised 1.5 m
    assert outcome.details["recovery"] == "set_down" and outcome.details["drop_events"] == 0
    _upright_near_pick(outcome, loaded)


@pytest.mark.parametrize(
    ("target", "joint", "kind"),
    [
        ("lift", "iiwa_joint_2", "joint_limit_on_lift"),
        ("lift", None, "ik_failed"),
        ("grasp", "iiwa_joint_2", "ik_failed"),
    ],
)
def test_a_lost_ik_is_named_by_its_stage_and_whether_a_joint_sat_at_its_limit(
    target, joint, kind
) -> None:
    error = InterpolationError(0.25, np.eye(4), joint, 0.01 if joint else None)
    stage = Stage(name=target, skill="interpolated_move", params={"target": target})
    failure = ik_failure(error, stage, 3.0)
    assert failure.kind == kind and failure.time == 3.0
    assert failure.data["fraction"] == 0.25 and failure.data.get("joint") == (
        joint if kind == "joint_limit_on_lift" else None
    )


class ForcedFailure(JobFailure):
    """The failure the test's stage raises once the product is lifted."""

    kind = "forced"


class PlateBelowParams(BaseModel):
    model_config = ConfigDict(extra="forbid")


@skill("plate_below")
class PlateBelow(StageSkill):
    """A test stage after the lift: a plate appears 1 cm under the held product in the holding
    world (the way back down collides), then the stage fails."""

    Params = PlateBelowParams

    def run(self, ctx: StageContext) -> StageResult:
        T_world_box = np.eye(4)
        T_world_box[:3, 3] = ctx.T_base_object[:3, 3] + [
            0.0,
            0.0,
            ctx.task.planner.lift_height - 0.01,
        ]
        plate = Box("plate", T_world_box, np.array([0.3, 0.3, 0.005]), "a test plate")
        holding = ctx.worlds["holding"]
        ctx.worlds["holding"] = World(ctx.robot, [*holding.boxes, plate], holding.held)
        raise ForcedFailure("the test fails the job with the product lifted", ctx.time())


def test_a_blocked_way_back_holds_the_product_and_stops_without_opening(standing, tmp_path) -> None:
    """The job after it does not run: its start would open the fingers."""
    loaded, plan = standing
    registry = SkillRegistry.default()
    registry.register(PlateBelow)
    names = [s.name for s in loaded.pipeline.stages]
    stages = [
        *loaded.pipeline.stages[: names.index("lift") + 1],
        Stage(name="fail", skill="plate_below"),
    ]
    job = loaded.task.jobs[0]
    task = loaded.task.model_copy(update={"jobs": [job, job.model_copy(update={"name": "next"})]})
    plan = dataclasses.replace(
        plan, jobs=(plan.jobs[0], dataclasses.replace(plan.jobs[0], job="next"))
    )
    loaded = dataclasses.replace(
        loaded, task=task, pipeline=loaded.pipeline.model_copy(update={"stages": stages})
    )
    first, second = execute(loaded, plan, tmp_path, registry).outcomes
    assert first.failure == "forced" and first.details["recovery"] == "held_and_stopped"
    assert first.details["drop_events"] == 0
    lifted = np.asarray(first.details["product_pose"])[2, 3] - job.pick.xyz[2]
    assert lifted == pytest.approx(loaded.task.planner.lift_height, abs=0.01)  # still held up
    assert second.failure == "halted_holding" and second.details["job"] == job.name
    assert second.details["drop_events"] == 0 and not second.stages
