"""Where a placed product rests, as one typed observation, and the target area it is judged against.

The camera's estimate (runner.execution.placement_inspection) and a backend's ground truth
(runner.api.ground_truth) both end here: a pose T_world_object (4, 4) [m] of the product's
bottom-face centre becomes a PlacementObservation by the same geometry, so the verdict of
runner.execution.placement_verdict reads the same fields from either. The state is the tilt's: within
UPRIGHT_TILT upright, from FALLEN_TILT on fallen (lying on a side), leaning in between.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from runner.config.cell import CellConfig
from runner.config.fixture import Shelf
from runner.config.object import ObjectConfig
from runner.config.product_box import product_size
from runner.config.task import PlaceTarget
from runner.execution.row_blocks import matmul_rows
from runner.strict_json import number

UPRIGHT_TILT = 0.1  # a product tilted at most this much [rad] stands upright (~6 deg)
FALLEN_TILT = 1.2  # from this tilt on [rad] it lies on a side face (~69 deg)
FACING_TOLERANCE = 0.02  # a product within this of its facing's centre [m] stands in that facing
SPOT_SLACK = FACING_TOLERANCE  # a product this far beyond its footprint is still on its spot [m]
UPRIGHT, LEANING, FALLEN, HELD, UNSEEN = "upright", "leaning", "fallen", "held", "unseen"


@dataclass(frozen=True)
class TargetArea:
    """A job's target: T_world_target (4, 4) the upright place frame (bottom-face centre, x out of
    the facing), the facing's name (None on a desk), the board's part that belongs to it in that
    frame (x_back..x_front, |y| <= half_width [m]), the asked tilt [rad], the product size (3,)."""

    T_world_target: np.ndarray
    facing: str | None
    x_back: float
    x_front: float
    half_width: float
    asked_tilt: float
    size: np.ndarray

    def local(self, p_world: np.ndarray) -> np.ndarray:
        """Points (n, 3) [m] of the world in the target frame."""
        T = self.T_world_target
        return matmul_rows(np.asarray(p_world, float) - T[:3, 3], T[:3, :3])

    def contains(self, p_world: np.ndarray) -> bool:
        """Whether every point (n, 3) lies over the target's part of the board."""
        local = self.local(p_world)
        return bool(
            np.all(
                (local[:, 0] >= self.x_back)
                & (local[:, 0] <= self.x_front)
                & (np.abs(local[:, 1]) <= self.half_width)
            )
        )


def spot_area(T_world_spot: np.ndarray, tilt: float, size: np.ndarray) -> TargetArea:
    """A spot on a top (`place.at`, T_world_spot (4, 4)): the product's footprint turned any way
    and SPOT_SLACK around it [m], so that a neighbour on its own spot is not taken for it."""
    reach = float(np.hypot(size[0], size[1])) / 2 + SPOT_SLACK
    return TargetArea(T_world_spot, None, -reach, reach, reach, tilt, size)


def target_area(cell: CellConfig, target: PlaceTarget, product: ObjectConfig) -> TargetArea:
    """The TargetArea of a job's target for its product."""
    fixture, size = cell.fixture(target.fixture), product_size(product)
    if not isinstance(fixture, Shelf) and target.at is not None:
        return spot_area(fixture.T_world_top() @ target.at.matrix(), target.tilt, size)
    if not isinstance(fixture, Shelf):
        depth, width, _ = fixture.size
        return TargetArea(
            fixture.T_world_top(), None, -depth / 2, depth / 2, width / 2, target.tilt, size
        )
    depth, width, _ = fixture.size
    t, facings = fixture.board, fixture.layer(target.layer).facings
    slack = 0.001  # a product touching a neighbour or a side panel is still in its facing [m]
    return TargetArea(
        fixture.T_world_slot(target.layer, target.facing),
        f"{target.fixture}/{target.layer}/{target.facing}",
        -depth / 2 + 1.5 * t - slack,
        depth / 2 + t / 2,
        (width - 2 * t) / len(facings) / 2 + slack,
        target.tilt,
        size,
    )


@dataclass(frozen=True)
class PlacementObservation:
    """A placed product as `source` ("camera" or "ground_truth") saw it.

    T_world_object (4, 4) [m] or None when unseen; offset (dx, dy) [m] of its origin from the
    target's in the target frame; tilt [rad] of its z-axis off vertical; state (upright, leaning,
    fallen, held, unseen); in_target: standing within FACING_TOLERANCE of the facing's centre (on a
    desk: on its top); in_area: the whole box over the target's part of the board; points: depth
    points it was fitted to, residual [m] their RMS distance to the fitted face; moved [m]: how far
    it went since the view before a push (None for a placement)."""

    source: str
    T_world_object: np.ndarray | None
    offset: tuple[float, float]
    tilt: float
    state: str
    in_target: bool
    in_area: bool
    points: int = 0
    residual: float = 0.0
    moved: float | None = None

    @property
    def distance(self) -> float:
        """Horizontal distance [m] of the product's origin from the target's."""
        return math.hypot(*self.offset)

    def to_dict(self) -> dict:
        """JSON-ready: the pose as xyz [m] (None when there is none), the numbers strict (an unseen
        or held product's are Undefined, saying why)."""
        why = f"no pose: the product is {self.state}"
        p = (
            None
            if self.T_world_object is None
            else [round(float(v), 5) for v in self.T_world_object[:3, 3]]
        )
        moved = math.nan if self.moved is None else self.moved
        return {
            "source": self.source,
            "state": self.state,
            "xyz": p,
            "offset": number(round(self.distance, 5), why),
            "dx": number(round(self.offset[0], 5), why),
            "dy": number(round(self.offset[1], 5), why),
            "tilt": number(round(self.tilt, 4), why),
            "in_target": self.in_target,
            "in_area": self.in_area,
            "points": self.points,
            "residual": round(self.residual, 5),
            "moved": number(round(moved, 5), "no view before a push"),
        }


def tilt_of(T_world_object: np.ndarray) -> float:
    """Angle [rad] between the object's z-axis and the world's vertical."""
    return math.acos(max(-1.0, min(1.0, float(T_world_object[2, 2]))))


def state_of(tilt: float) -> str:
    """upright, leaning or fallen by the tilt [rad]."""
    return UPRIGHT if tilt <= UPRIGHT_TILT else (FALLEN if tilt >= FALLEN_TILT else LEANING)


def box_corners_world(T_world_object: np.ndarray, size: np.ndarray) -> np.ndarray:
    """The 8 corners (8, 3) [m] of the product's box at T_world_object."""
    signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (0, 2)], float) / 2
    return (signs * size) @ T_world_object[:3, :3].T + T_world_object[:3, 3]


def observed(
    source: str,
    T_world_object: np.ndarray,
    area: TargetArea,
    points: int = 0,
    residual: float = 0.0,
    before: PlacementObservation | None = None,
) -> PlacementObservation:
    """The observation of a product resting at T_world_object (4, 4); `before`: the view before a
    push."""
    dx, dy = (float(v) for v in area.local(T_world_object[:3, 3][None])[0, :2])
    tilt = tilt_of(T_world_object)
    in_area = area.contains(box_corners_world(T_world_object, area.size))
    in_target = in_area if area.facing is None else math.hypot(dx, dy) <= FACING_TOLERANCE
    moved = None
    if before is not None and before.T_world_object is not None:
        moved = float(np.hypot(*(T_world_object[:2, 3] - before.T_world_object[:2, 3])))
    return PlacementObservation(
        source,
        T_world_object,
        (dx, dy),
        tilt,
        state_of(tilt),
        in_target and tilt < FALLEN_TILT,
        in_area,
        points,
        residual,
        moved,
    )


def not_resting(source: str, state: str) -> PlacementObservation:
    """A product the fingers still hold (state HELD) or the camera does not find (UNSEEN)."""
    return PlacementObservation(source, None, (math.nan, math.nan), math.nan, state, False, False)
