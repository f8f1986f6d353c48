"""Cartesian interpolation of the grasp frame (approach (4.8) and lift, 4.3.2)."""

import numpy as np

from runner.execution.timed_cartesian_move import JointMove, interpolated_move
from runner.execution.joint_reference import spline_state
from runner.execution.stage_context import StageContext, StageResult
from runner.registry import skill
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


def stream_move(ctx: StageContext, move: JointMove) -> None:
    """Stream a timed joint move through the control loop."""
    ctx.loop.follow(lambda t: spline_state(move.spline, min(t, move.duration)), move.duration)


@skill("interpolated_move")
class InterpolatedMove:
    """Move the grasp frame linearly in translation and by slerp in rotation to a target."""

    Params = InterpolatedMoveParams

    def run(self, ctx: StageContext) -> StageResult:
        """Interpolate from the commanded grasp pose to the target, IK per sample."""
        T_now = ctx.T_base_grasp()
        if ctx.params.target == "grasp":
            T_goal, planned = T_base_grasp_target(ctx, T_now), "R2"
        else:
            T_goal, planned = T_base_lift_target(ctx, T_now), "R3"
        q_hint = ctx.request(planned).segments[-1].q_end  # the plan's configuration there
        move = interpolated_move(ctx.robot, ctx.loop.command.q, T_goal, ctx.params.speed, ctx.params.angular_speed,
                                 q_hint)
        stream_move(ctx, move)
        error = float(np.linalg.norm(ctx.T_base_grasp()[:3, 3] - T_goal[:3, 3]))
        return StageResult(f"{ctx.params.target}: {move.duration:.2f} s", {"position_error": error})
