"""Open the fingers and leave the product on its support."""

from __future__ import annotations

from runner.api import StageContext, StageResult, StageSkill, skill
from runner.api.config import PLACE_HOVER
from runner.api.failures import PLACE
from runner.api.motion import retreat_direction
from skills.catalog import ReleaseParams
from skills.placement_look import inspection

RELEASED_FORCE = 0.2  # the force ramp ends here, then the fingers open [N]
OPENING_SPEED = 0.05  # [m/s]
RETREAT_SPEED = 0.05  # [m/s]
SET_DOWN_SPEED = 0.01  # [m/s]


def ramp_down(ctx: StageContext, rate: float) -> None:
    """Grasp force from the last command down to RELEASED_FORCE at `rate` [N/s]; the controller stops."""
    f0 = ctx.controller.state.f_n if ctx.controller is not None else ctx.gripper_state().force
    ctx.remove_controller()
    duration = max(f0 - RELEASED_FORCE, 0.0) / rate
    end = ctx.time() + duration
    while ctx.time() < end - 1e-9:
        ctx.command_grasp_force(RELEASED_FORCE + rate * (end - ctx.time()))
        ctx.hold(ctx.period)


def set_down_depth(ctx: StageContext) -> float:
    """How far [m] to lower the product onto the board before letting go.

    The planner's place pose leaves the lowest edge PLACE_HOVER above the board. Let go there, a
    product held tilted on purpose (4.4.3) swings in the loosening fingers towards hanging upright
    and lands off its facing: a tilted target is set down first, so the board holds its edge and
    gravity then rocks it upright, leans it on what it meets, or lets it fall. An upright target
    is let go from the hover: whatever the grasp turned it by settles hanging before it lands.
    """
    if ctx.params.set_down is not None:
        return ctx.params.set_down
    return PLACE_HOVER - 0.001 if abs(ctx.job.place.tilt) > 0.0 else 0.0


def set_down(ctx: StageContext, depth: float) -> None:
    """Lower the grasp frame by `depth` [m] (< 0: raise it back, open, before the retreat) at SET_DOWN_SPEED."""
    T_goal = ctx.T_base_grasp()
    T_goal[2, 3] -= depth
    ctx.move_to(T_goal, SET_DOWN_SPEED, 0.5)


def retreat(ctx: StageContext, distance: float) -> None:
    """Back the grasp frame off horizontally, away from the approach axis, by `distance` [m]."""
    T = ctx.T_base_grasp()
    T_goal = T.copy()
    T_goal[:3, 3] += distance * retreat_direction(T)
    ctx.move_to(T_goal, RETREAT_SPEED, 0.5)


@skill("release", snapshots=True)
class Release(StageSkill):
    """Ramp the grasp force down, open by `opening`, retreat along the approach axis."""

    Params = ReleaseParams

    def run(self, ctx: StageContext) -> StageResult:
        """Release, retreat, look at where the product came to rest and judge it."""
        p = ctx.params
        depth = set_down_depth(ctx)
        if depth > 0.0:
            set_down(ctx, depth)
        ramp_down(ctx, p.force_rate)
        width = 2.0 * ctx.held.opening + p.opening
        ctx.command_gripper_velocity(OPENING_SPEED)
        ctx.until(lambda: ctx.gripper_state().width >= width, 2.0)
        ctx.command_gripper_velocity(0.0)
        ctx.use_world("placed", ctx.held.opening + p.opening / 2)
        if depth > 0.0:
            set_down(ctx, -depth)
        retreat(ctx, p.retreat)
        record, failure = inspection(ctx, PLACE)
        if failure is not None:
            raise failure
        seen = record.camera
        return StageResult(
            f"placed {seen.state} in {record.area.facing or 'the desk top'} (offset "
            f"{seen.distance:.3f} m, tilt {seen.tilt:.3f} rad, by the camera)",
            {"placement": {"target": record.area.facing, **seen.to_dict()}},
        )
