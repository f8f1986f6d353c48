"""The blind push of a placed product deeper into its facing (end of 4.4.1)."""

from __future__ import annotations

import numpy as np
from pydantic import Field

from runner.config.types import PositiveFloat, StrictModel
from runner.execution.cartesian_interpolation import interpolated_move
from runner.execution.stage_context import StageContext, StageResult
from runner.planning.cell_scene import product_size
from runner.registry import skill
from skills.interpolated_move import stream_move
from skills.release import retreat_direction

CLOSING_SPEED = 0.05  # [m/s]
CLOSED = 0.001  # the fingers count as closed under this opening [m]
CLEARANCE = 0.01  # the grasp origin stays this far outside the product's box [m]


def depth_behind_face(product, T_object_grasp: np.ndarray) -> float:
    """Distance [m] from the grasp origin back along −x_grasp to the product's box surface."""
    size = product_size(product)
    half, centre = size / 2, np.array([0.0, 0.0, size[2] / 2])
    p, d = T_object_grasp[:3, 3] - centre, -T_object_grasp[:3, 0]
    exits = [(half[i] - np.sign(d[i]) * p[i]) / abs(d[i]) for i in range(3) if abs(d[i]) > 1e-9]
    return float(min(exits))


def translate(ctx: StageContext, direction: np.ndarray, distance: float, speed: float) -> None:
    """Move the grasp frame by `distance` [m] along the unit vector `direction` (3,), orientation kept."""
    T_goal = ctx.T_base_grasp()
    T_goal[:3, 3] += distance * direction
    stream_move(ctx, interpolated_move(ctx.robot, ctx.loop.command.q, T_goal, speed, 0.5))


@skill("push")
class Push:
    """Close the gripper, touch the product's front face and push it back by `distance`."""

    class Params(StrictModel):
        distance: PositiveFloat = Field(default=0.03, description="Push depth into the facing [m].")
        speed: PositiveFloat = Field(default=0.03, description="Push speed [m/s].")
        retreat: PositiveFloat = Field(default=0.08, description="How far the release backed off [m].")

    def run(self, ctx: StageContext) -> StageResult:
        """Closed fingers forward to the front face (+ distance where the backend allows), then back.

        The simulator neither moves placed products on contact nor tells a push from a grasp: a
        closed hand whose grasp origin enters a product picks it. The stroke therefore stops
        CLEARANCE short of the face there, and the push depth is reported as not executed.
        """
        p, backend = ctx.params, ctx.backend
        backend.command_gripper_velocity(-CLOSING_SPEED)
        ctx.loop.until(lambda: backend.gripper_state().width <= CLOSED, 3.0)
        ctx.loop.world, ctx.loop.opening = None, 0.0  # a push touches the product on purpose
        direction = -retreat_direction(ctx.T_base_grasp())
        touch = p.retreat - depth_behind_face(ctx.product, ctx.grasp.pose.matrix()) - CLEARANCE
        pushed = 0.0 if getattr(backend, "scene", None) is not None else p.distance
        stroke = max(touch + pushed, 0.0)
        translate(ctx, direction, stroke, p.speed)
        translate(ctx, -direction, stroke, p.speed)
        backend.command_gripper_velocity(CLOSING_SPEED)
        return StageResult(f"stroke {stroke:.3f} m, pushed {pushed:.3f} m of {p.distance:.3f} m",
                           {"stroke": stroke, "pushed": pushed})
