"""Cartesian interpolation of the grasp frame (approach (4.8) and lift, 4.3.2)."""

import numpy as np

from runner.api import StageContext, StageResult, StageSkill, skill
from skills.catalog import InterpolatedMoveParams


def T_base_grasp_target(ctx: StageContext, T_base_pregrasp: np.ndarray) -> np.ndarray:
    """T_g^b = T_v^b (T_v^j)^-1 T_g^j, eq. (4.8): the grasp as seen from the reached pre-grasp."""
    T_object_pregrasp = ctx.grasp.pregrasp.pose.matrix()
    return T_base_pregrasp @ np.linalg.inv(T_object_pregrasp) @ ctx.grasp.pose.matrix()


def T_base_lift_target(ctx: StageContext, T_base_grasp: np.ndarray) -> np.ndarray:
    """T_l^b: the grasp pose raised by the task's lift height [m] (4.5)."""
    T = T_base_grasp.copy()
    T[2, 3] += ctx.task.planner.lift_height
    return T


@skill("interpolated_move")
class InterpolatedMove(StageSkill):
    """Move the grasp frame linearly in translation and by slerp in rotation to a target."""

    Params = InterpolatedMoveParams

    def run(self, ctx: StageContext) -> StageResult:
        """Interpolate from the commanded grasp pose to the target, IK per sample."""
        T_now = ctx.T_base_grasp()
        if ctx.params.target == "grasp":
            T_goal, planned = T_base_grasp_target(ctx, T_now), "R2"
        else:
            T_goal, planned = T_base_lift_target(ctx, T_now), "R3"
        q_hint = (
            ctx.request(ctx.params.request or planned).segments[-1].q_end
        )  # the plan's configuration there
        move = ctx.move_to(T_goal, ctx.params.speed, ctx.params.angular_speed, q_hint)
        error = float(np.linalg.norm(ctx.T_base_grasp()[:3, 3] - T_goal[:3, 3]))
        return StageResult(f"{ctx.params.target}: {move.duration:.2f} s", {"position_error": error})
