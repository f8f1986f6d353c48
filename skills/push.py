"""The blind push of a placed product deeper into its facing (end of 4.4.1).

"A last blind pre-programmed maneuver that pushes a bit the object inside the facing to leave
enough room for a further one": the fingers close, the hand goes down in front of the product to
`height` above the board, up to `gap` short of where the product's front face should be (the
target facing's front, the product standing upright in it), strokes `distance` along the facing's
depth axis, and comes back the same way. The product moves by about distance − gap; how far it
really moved the camera sees, from a view before (the release's) and one after, judged like a
placement.

Pushing low is the thesis' blind choice made explicit: the board's friction, applied as high as the
grasp (the front grasp holds P_B at 3/4 of its height), tips a tall narrow box over its far edge.
Where the closed hand cannot get under the product's CoM without touching the shelf (the camera
hangs 6 cm under the wrist), the push is skipped and the stage says so.
"""

from __future__ import annotations

import numpy as np

from runner.api import StageContext, StageResult, StageSkill, skill
from runner.api.failures import PUSH
from runner.api.motion import T_base_world, product_size
from skills.catalog import PushParams
from skills.placement_look import checked_moves, inspection

CLOSING_SPEED = 0.05  # [m/s]
CLOSED = 0.001  # the fingers count as closed under this opening [m]
PAD_HALF_LENGTH = 0.01  # half the two closed pads' thickness along the grasp axis [m]
HEIGHT_STEP = 0.01  # the push height is raised by this until the hand clears the shelf [m]
SAME_POSE = 1e-9  # levelled poses this close [m, rad] to the hand's are the hand's (rounding)
# The fingers close only this far [m] before the face: a product that rocked back upright towards the
# hand after a tilted release may still stand between the open fingers.
CLOSING_CLEARANCE = 0.01


class PushGeometry:
    """Where the push goes, in the base frame: T_base_slot (4, 4) of the target, the product's front face.

    pad_radius [m]: the cell's `pad.radius`, the closed hand's front ahead of the grasp origin.
    """

    def __init__(self, ctx: StageContext) -> None:
        target, cell = ctx.job.place, ctx.cell
        T_world_slot = cell.fixture(target.fixture).T_world_slot(target.layer, target.facing)
        self.T_base_slot = T_base_world(cell) @ T_world_slot
        self.depth = -self.T_base_slot[:3, 0]  # into the facing, unit (3,)
        self.size = product_size(ctx.product)
        self.pad_radius = cell.pad.radius

    def front(self, T_base_grasp: np.ndarray) -> float:
        """How far the closed pads reach ahead of the grasp origin along the push direction [m]."""
        along_axis = abs(float(T_base_grasp[:3, 2] @ self.depth))
        across = float(np.sqrt(max(1.0 - along_axis**2, 0.0)))
        return self.pad_radius * across + PAD_HALF_LENGTH * along_axis

    def gap(self, T_base_grasp: np.ndarray) -> float:
        """How far [m] the closed pads' front is before the front face of the product upright on the slot."""
        slot = self.T_base_slot[:3, 3]
        return (
            float((slot - T_base_grasp[:3, 3]) @ self.depth)
            - self.size[0] / 2
            - self.front(T_base_grasp)
        )

    def height(self, T_base_grasp: np.ndarray) -> float:
        """Height [m] of the grasp origin above the board."""
        return float(T_base_grasp[2, 3] - self.T_base_slot[2, 3])

    def standoff(self, T_base_grasp: np.ndarray, gap: float, height: float) -> np.ndarray:
        """Grasp pose (4, 4): orientation kept, at `height` [m] above the board, the pads `gap` [m] before
        the front face of the product standing upright on the slot."""
        p = T_base_grasp[:3, 3] + (self.gap(T_base_grasp) - gap) * self.depth
        p[2] = self.T_base_slot[2, 3] + height
        T = T_base_grasp.copy()
        T[:3, 3] = p
        return T


def levelled(T_base_grasp: np.ndarray) -> np.ndarray:
    """The grasp pose (4, 4) turned about its grasp axis z until the approach axis x is horizontal.

    After a gripper pivot the hand comes from below or above the board's plane; a push with it
    level keeps the palm and the camera off the board.
    """
    z = T_base_grasp[:3, 2]
    x = T_base_grasp[:3, 0] - (T_base_grasp[:3, 0] @ [0.0, 0.0, 1.0]) * np.array([0.0, 0.0, 1.0])
    x -= (x @ z) * z
    if np.linalg.norm(x) < 1e-6:
        return T_base_grasp.copy()
    x /= np.linalg.norm(x)
    T = T_base_grasp.copy()
    T[:3, :3] = np.column_stack([x, np.cross(z, x), z])
    return T


def hands(T_base_grasp: np.ndarray) -> list[np.ndarray]:
    """The hand poses (4, 4) a push is tried with: as it is, then levelled unless that is the same
    pose within SAME_POSE [m, rad] (a hand already level: its push was just tried)."""
    level = levelled(T_base_grasp)
    same = np.allclose(level, T_base_grasp, rtol=0.0, atol=SAME_POSE)
    return [T_base_grasp] if same else [T_base_grasp, level]


def waypoints(
    T_back: np.ndarray, T_standoff: np.ndarray, distance: float, depth: np.ndarray
) -> list[np.ndarray]:
    """Grasp poses (4, 4) of the push: down in front of the product, to the standoff, `distance` [m] along
    `depth` (3,), back to the standoff, up, and back to T_back."""
    T_low, T_pushed = T_standoff.copy(), T_standoff.copy()
    T_low[:2, 3] = T_back[:2, 3]
    T_pushed[:3, 3] += distance * depth
    return [T_low, T_standoff, T_pushed, T_standoff, T_low, T_back]


def push_moves(ctx: StageContext, geometry: PushGeometry, p) -> tuple[list, float] | None:
    """The checked moves of the lowest push from `p.height` up to `p.max_height` (default: the product's
    estimated CoM height), the hand as it is or levelled, and that height above the board [m]; None when
    none clears the shelf.

    The blind push does not know the board's friction μ_b. At height h a box tips over its far edge
    once μ_b > lever / (h − μ_c reach) (moments about that edge, the pads' friction μ_c
    holding the face down): P_A at 11 cm already for μ_b > 0.36, or 0.23 if the pads slip on it. At
    or under its CoM it slides for any board up to half its depth over the CoM height (P_A 0.36, P_B
    0.32), whatever the pads do.
    """
    T_now = ctx.T_base_grasp()
    top = float(ctx.product.com[2]) if p.max_height is None else p.max_height
    for h in np.arange(p.height, top + 1e-9, HEIGHT_STEP):
        for T_hand in hands(T_now):
            T_standoff = geometry.standoff(T_hand, p.gap, float(h))
            moves = checked_moves(
                ctx, waypoints(T_now, T_standoff, p.distance, geometry.depth), p.speed
            )
            if moves is not None:
                return moves, float(h)
    return None


@skill("push")
class Push(StageSkill):
    """Close the gripper, push the placed product `distance` into its facing, come back."""

    Params = PushParams

    def run(self, ctx: StageContext) -> StageResult:
        """Closed fingers down in front of the product, stroke, back; the push event is judged."""
        p = ctx.params
        if ctx.job.place.layer is None:
            return StageResult("no facing to push into (desk target)", {"pushed": 0.0})
        geometry, T_now = PushGeometry(ctx), ctx.T_base_grasp()
        if geometry.gap(T_now) < CLOSING_CLEARANCE:
            T_clear = geometry.standoff(T_now, CLOSING_CLEARANCE, geometry.height(T_now))
            ctx.move_to(T_clear, p.speed, 0.5)
        found = push_moves(ctx, geometry, p)
        if found is None:
            return StageResult(
                f"push skipped: the closed hand cannot get low enough (under "
                f"{p.max_height or ctx.product.com[2]:.3f} m) without touching the shelf",
                {"pushed": 0.0, "skipped": True},
            )
        moves, height = found
        ctx.command_gripper_velocity(-CLOSING_SPEED)
        ctx.until(lambda: ctx.gripper_state().width <= CLOSED, 3.0)
        ctx.use_world("placed", 0.0)  # the shelf is checked; the product is touched on purpose
        for move in moves:
            ctx.move(move)
        ctx.command_gripper_velocity(CLOSING_SPEED)
        record, failure = inspection(ctx, PUSH)
        if failure is not None:
            raise failure
        seen = record.camera
        metrics = {
            "stroke": p.distance,
            "pushed": seen.moved,
            "push_height": height,
            "tilt": seen.tilt,
            "in_facing": seen.in_area,
        }
        return StageResult(
            f"pushed {seen.moved or 0.0:.4f} m (by the camera) by a "
            f"{p.distance:.3f} m stroke from {p.gap:.3f} m off the face, "
            f"{height:.2f} m above the board",
            metrics,
        )
