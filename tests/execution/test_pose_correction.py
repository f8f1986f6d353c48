"""Plans that survive the servo's correction (issue 12): a left-shelf job at −3° yaw, end to end.

Before the limit task and the pose-spread check, P_B's front grasp on the left of the tray was
planned with joint 5 about 0.06 rad off its limit; with the product standing −3° off its rough
pose, the servo's correction pushed the lift over it ("IK failed 43% along the interpolated move").
"""

from __future__ import annotations

import numpy as np
import pytest

from runner.config.types import Pose
from runner.planning.task_planner import plan_task
from tests.execution.conftest import execute, variant

YAW = -0.0524  # −3° [rad]


@pytest.mark.slow
def test_a_left_shelf_job_standing_minus_3_degrees_off_is_servoed_grasped_lifted_and_placed(
    shipped, registry, tmp_path
) -> None:
    loaded = variant(shipped, "pb_left_top", skip=("push",))
    offset = Pose(xyz=[-0.006, 0.01, 0.0], rpy=[0.0, 0.0, YAW])
    job = loaded.task.jobs[0].model_copy(update={"sim_offset": offset})
    loaded = variant(
        loaded, "pb_left_top", skip=("push",), task=loaded.task.model_copy(update={"jobs": [job]})
    )
    plan = plan_task(loaded.task, loaded.products, loaded.cell)
    chosen = plan.jobs[0].chosen
    assert chosen.spread.margin >= loaded.task.planner.pose_uncertainty.joint_margin
    outcome = execute(loaded, plan, tmp_path, registry).outcomes[0]
    assert outcome.success, outcome.line()
    correction = outcome.metrics["object_pose_correction"][0]
    assert 0.005 < correction < 0.03  # the servo really moved the grasp by the offset's ~1.2 cm
    assert np.isfinite(outcome.metrics["stages"]["lift"]["position_error"])
