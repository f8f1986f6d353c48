"""The push stage (end of 4.4.1) on the simulator: the placed product really slides deeper into its facing."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from runner.config import ConfigLoader
from runner.execution.task_run import run_task
from runner.planning.task_planner import plan_task
from runner.registry import SkillRegistry
from skills.push import hands
from tests.execution.conftest import variant

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def standing_with_push():
    """P_B to the top left facing, the shipped pipeline without the servo (staged at its rough pose)."""
    registry = SkillRegistry.default()
    loaded = variant(
        ConfigLoader(registry).load_task(ROOT / "tasks" / "refill.yaml"),
        "pb_left_top",
        skip=("visual_servo",),
    )
    return loaded, plan_task(loaded.task, loaded.products, loaded.cell), registry


def test_a_3_cm_push_takes_the_placed_product_3_cm_less_the_standoff_past_its_planned_place_upright(
    standing_with_push, tmp_path
) -> None:
    loaded, plan, registry = standing_with_push
    push = next(s for s in loaded.pipeline.stages if s.skill == "push")
    assert push.params["distance"] == 0.03
    outcome = run_task(loaded, plan=plan, runs=tmp_path, registry=registry).outcomes[0]
    assert outcome.success, outcome.line()
    pushed = outcome.metrics["stages"]["push"]
    gap = 0.005  # the skill's default standoff
    # P_B's true CoM lies 4 mm off its hanging line: the vertical object pivot lets it hang
    # ~0.08 rad off the box's axis and it lands deeper than planned (the camera's dx < 0, in the
    # facing frame); the stroke starts from the planned face, so it ends the push where planned.
    landed = outcome.metrics["stages"]["release"]["placement"]["dx"]
    assert 0.03 - gap - 0.003 <= pushed["pushed"] - landed <= 0.03 - gap + 0.002
    assert pushed["in_facing"] and pushed["tilt"] < 0.01
    seen = outcome.to_dict()["inspections"][-1]  # the view after the push, truth beside
    assert seen["kind"] == "push" and seen["verdict_matches_truth"]
    assert abs(seen["ground_truth"]["moved"] - pushed["pushed"]) < 0.002


def test_where_the_closed_hand_cannot_get_under_the_com_the_push_is_skipped_and_said_so(
    tmp_path,
) -> None:
    """P_A in the low bottom facing after its gripper pivot: the closed hand clears the board only from
    11 cm up, above P_A's 7 cm CoM, where a board of friction over 0.36 would tip it; the stage skips
    the push and the placement stands."""
    registry = SkillRegistry.default()
    loaded = variant(
        ConfigLoader(registry).load_task(ROOT / "tasks" / "refill.yaml"),
        "pa_right_bottom",
        skip=("visual_servo",),
    )
    plan = plan_task(loaded.task, loaded.products, loaded.cell)
    outcome = run_task(loaded, plan=plan, runs=tmp_path, registry=registry).outcomes[0]
    assert outcome.success, outcome.line()
    assert outcome.metrics["stages"]["push"] == {"pushed": 0.0, "skipped": True}


def _hand(pitch: float) -> np.ndarray:
    """A grasp pose (4, 4) whose approach axis x is `pitch` [rad] off horizontal, z horizontal."""
    c, s = np.cos(pitch), np.sin(pitch)
    T = np.eye(4)
    T[:3, :3] = np.column_stack([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])[:, [0, 2, 1]]
    T[:3, :3][:, 1] = np.cross(T[:3, 2], T[:3, 0])
    T[:3, 3] = (0.5, 0.1, 0.3)
    return T


def test_a_hand_already_level_is_tried_once_and_a_tilted_one_also_levelled():
    level, tilted = _hand(0.0), _hand(0.3)
    assert len(hands(level)) == 1 and hands(level)[0] is level
    tried = hands(tilted)
    assert len(tried) == 2 and tried[0] is tilted
    assert abs(tried[1][2, 0]) < 1e-12  # the second one's approach axis is horizontal
