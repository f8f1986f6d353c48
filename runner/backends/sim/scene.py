"""The cell's products: resting on the tray and shelves, picked when the fingers close, let go on release.

A product rests on the highest support (a fixture's collision box) under its centre. It is
picked when the pads close on it from either side (the grasp origin inside the product, the
opening just below its thickness along the grasp axis: closed fingers pressed into a product
push it, they do not pick it); while it still touches its support the support carries it and
the in-hand physics are frozen. Free products move by MuJoCo (runner.backends.sim.mujoco_scene):
released, knocked or pushed, they come to rest where its contacts put them, and `report` says
where that is (support, tilt, state, the nearest shelf slot's facing and the offset from it).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from runner.backends.sim.in_hand_object import InHandPose
from runner.backends.sim.object_truth import box_corners, box_size
from runner.backends.sim.settling import FALLEN, UPRIGHT, tilt_of

CONTACT_GAP = 0.002  # a product this close above a support [m] rests on it
# Closing pads meet the faces between two 100 Hz scene ticks: by then they are inside them by at most
# one tick of closing (4 mm at the WSG's top speed) plus the pad's penetration [m per pad].
PICK_PENETRATION = 0.006
FAR_SLACK = 1e-9  # what graspable()'s float pre-test keeps in hand for rounding [m]
OVERLAP_SLACK = 0.001  # a box this far past a facing's edge [m] is still in it (against a wall)


@dataclass
class Product:
    """A product of the scene; T_world_object (4,4) [m]; T_object_grasp set while it is held."""

    name: str
    config: object  # runner.config.object.ObjectConfig
    T_world_object: np.ndarray
    T_object_grasp: np.ndarray | None = None
    # box_size and box_corners of config.geometry, formed on first use (a config never changes)
    _box: tuple[np.ndarray, np.ndarray] | None = field(default=None, repr=False, compare=False)

    def box(self) -> tuple[np.ndarray, np.ndarray]:
        """Full extents (3,) [m] of the bounding box and its corners (8, 3) in the object frame."""
        if self._box is None:
            size = box_size(self.config.geometry)
            self._box = (size, box_corners(size))
        return self._box

    def corners_world(self, T_world_object: np.ndarray | None = None) -> np.ndarray:
        """Bounding-box corners in the world frame. Shape (8, 3)."""
        T = self.T_world_object if T_world_object is None else T_world_object
        return self.box()[1] @ T[:3, :3].T + T[:3, 3]

    def T_world_centre(self, T_world_object: np.ndarray | None = None) -> np.ndarray:
        """The box's centre frame (the object frame raised half its height). Shape (4, 4)."""
        T = (self.T_world_object if T_world_object is None else T_world_object).copy()
        T[:3, 3] += T[:3, 2] * self.box()[0][2] / 2.0
        return T


class Placement(NamedTuple):
    """Where a released product came to rest: support, resting tilt [rad], state ("upright", "leaning",
    "fallen") and what it leans on, tilt when let go [rad], nearest facing and offset [m] from its centre."""

    product: str
    support: str | None
    tilt: float
    upright: bool
    facing: str | None
    offset: float | None
    on_facing: bool
    in_facing: bool = False
    state: str = UPRIGHT
    leaning_on: str | None = None
    release_tilt: float = 0.0


def _far(product: Product, p_world: np.ndarray, margin: float = 0.005) -> bool:
    """True when p_world [m] lies clearly beyond the sphere of _near (by far more than the rounding
    of either test), from plain floats: _near would say False."""
    size = product.box()[0]
    T = product.T_world_object
    half = size[2] / 2.0
    d = [float(p_world[i] - (T[i, 2] * half + T[i, 3])) for i in range(3)]
    reach = float(np.linalg.norm(size)) / 2.0 + margin * math.sqrt(3.0) + FAR_SLACK
    return d[0] * d[0] + d[1] * d[1] + d[2] * d[2] > reach * reach


def _near(product: Product, p_world: np.ndarray, margin: float = 0.005) -> bool:
    """False when p_world [m] lies beyond the sphere around the product's box grown by margin [m]
    (then it is outside the box, and graspable() need not transform into the product frame)."""
    size = product.box()[0]
    centre = (
        product.T_world_object[:3, :3] @ np.array([0.0, 0.0, size[2] / 2.0])
        + product.T_world_object[:3, 3]
    )
    return float(np.linalg.norm(p_world - centre)) <= float(
        np.linalg.norm(size)
    ) / 2.0 + margin * math.sqrt(3.0)


_EYE = np.eye(4)  # copied: np.eye's own work costs more than the copy


def _rz(theta: float) -> np.ndarray:
    T = _EYE.copy()
    c, s = math.cos(theta), math.sin(theta)
    T[:2, :2] = [[c, -s], [s, c]]
    return T


class Scene:
    """Products among the cell's fixtures (runner.config.cell.CellConfig.fixtures)."""

    def __init__(
        self, fixtures: list, products: list[Product], facing_tolerance: float = 0.02
    ) -> None:
        self.fixtures = fixtures
        self.boxes = [box for f in fixtures for box in f.collision_boxes()]
        # The boxes stand still: their inverse rotations and origins, stacked for support_under.
        self._R_box_world = np.array([b.T_world_box[:3, :3].T for b in self.boxes]).reshape(
            -1, 3, 3
        )
        self._p_world_box = np.array([b.T_world_box[:3, 3] for b in self.boxes]).reshape(-1, 3)
        self._half_xy = np.array([np.asarray(b.size[:2], float) / 2.0 for b in self.boxes]).reshape(
            -1, 2
        )
        self._tops = np.array([b.T_world_box[2, 3] + b.size[2] / 2.0 for b in self.boxes])
        self.products = {p.name: p for p in products}
        self.facing_tolerance = facing_tolerance
        self._inverted: tuple[np.ndarray, np.ndarray] | None = None  # (T_object_grasp, inverse)

    # -- supports -------------------------------------------------------------------------
    def support_under(self, xy: np.ndarray, below: float) -> tuple[str | None, float]:
        """Highest box top [m] under the world point xy whose top is at or below `below` [m]."""
        best: tuple[str | None, float] = (None, -math.inf)
        if not self.boxes:
            return best
        offset = np.zeros((len(self.boxes), 3))  # the point at each box's height, from its origin
        offset[:, :2] = np.asarray(xy[:2], float) - self._p_world_box[:, :2]
        local = np.einsum("bij,bj->bi", self._R_box_world, offset)[
            :, :2
        ]  # (B, 2) in each box frame
        inside = np.all(np.abs(local) <= self._half_xy, axis=1) & (
            self._tops <= below + CONTACT_GAP
        )
        for i in np.flatnonzero(inside):
            if self._tops[i] > best[1]:
                best = (self.boxes[i].name, float(self._tops[i]))
        return best

    def resting(self, product: Product, T_world_object: np.ndarray) -> bool:
        """True when the product's lowest corner touches the support under its centre."""
        corners = product.corners_world(T_world_object)
        low, high = float(corners[:, 2].min()), float(corners[:, 2].max())
        if low - self._highest_top(high) > CONTACT_GAP:  # above any support it could be on
            return False
        _, top = self.support_under(T_world_object[:3, 3], high)
        return low - top <= CONTACT_GAP

    def _highest_top(self, below: float) -> float:
        """The highest box top [m] at or below `below` [m] anywhere (support_under's, wherever the
        point): no support under a point is higher."""
        tops = self._tops[self._tops <= below + CONTACT_GAP]
        return float(tops.max()) if len(tops) else -math.inf

    # -- picking --------------------------------------------------------------------------
    def graspable(self, T_world_grasp: np.ndarray, width: float) -> Product | None:
        """A free product the pads close on from either side: grasp origin inside it, its thickness along
        z_grasp at least the opening `width` [m] but not by more than PICK_PENETRATION per pad."""
        p_world = T_world_grasp[:3, 3]
        for product in self.products.values():
            if product.T_object_grasp is not None or _far(product, p_world):
                continue
            if not _near(product, p_world):
                continue
            T_object_grasp = np.linalg.solve(product.T_world_object, T_world_grasp)
            inside = product.config.geometry.contains(T_object_grasp[:3, 3].tolist(), margin=0.005)
            thickness = float(np.abs(T_object_grasp[:3, 2]) @ product.box()[0])
            if inside and width <= thickness <= width + 2.0 * PICK_PENETRATION:
                return product
        return None

    def pick(self, product: Product, T_world_grasp: np.ndarray) -> np.ndarray:
        """Start holding `product`; returns T_object_grasp (4,4) as the fingers found it."""
        product.T_object_grasp = np.linalg.solve(product.T_world_object, T_world_grasp)
        return product.T_object_grasp

    def held_pose(
        self, product: Product, T_world_grasp: np.ndarray, in_hand: InHandPose
    ) -> np.ndarray:
        """T_world_object of a held product that slid to `in_hand` in the fingers. Shape (4, 4)."""
        T_slip = _rz(in_hand.theta)
        T_slip[:2, 3] = (in_hand.x, in_hand.y)
        return T_world_grasp @ T_slip @ self._T_grasp_object(product.T_object_grasp)

    def _T_grasp_object(self, T_object_grasp: np.ndarray) -> np.ndarray:
        """The inverse of T_object_grasp (4, 4), inverted once per grasp (pick() makes a new one)."""
        if self._inverted is None or self._inverted[0] is not T_object_grasp:
            self._inverted = (T_object_grasp, np.linalg.inv(T_object_grasp))
        return self._inverted[1]

    # -- reporting ------------------------------------------------------------------------
    def report(
        self, product: Product, state: str, leaning_on: str | None, release_tilt: float = 0.0
    ) -> Placement:
        """Where a free product rests now (MuJoCo moved it there), in the words of a Placement."""
        support, _ = self.resting_on(product)
        corners = product.corners_world()
        facing, offset = self.nearest_facing(
            np.append(product.T_world_object[:2, 3], corners[:, 2].min())
        )
        on_facing = state != FALLEN and offset is not None and offset <= self.facing_tolerance
        return Placement(
            product.name,
            support,
            tilt_of(product.T_world_object),
            state == UPRIGHT,
            facing,
            offset,
            on_facing,
            self.in_facing(facing, corners),
            state,
            leaning_on,
            release_tilt,
        )

    def resting_on(self, product: Product) -> tuple[str | None, float]:
        """The support (name, top [m]) under a free product's centre."""
        corners = product.corners_world()
        return self.support_under(
            product.T_world_centre()[:3, 3], float(corners[:, 2].min()) + CONTACT_GAP
        )

    def nearest_facing(self, p_world: np.ndarray) -> tuple[str | None, float | None]:
        """Nearest shelf slot 'shelf/layer/facing' at this height and the horizontal offset from it [m]."""
        best: tuple[str | None, float | None] = (None, None)
        for name, shelf, layer, facing in self._slots():
            T = shelf.T_world_slot(layer.name, facing)
            if abs(T[2, 3] - p_world[2]) > 0.01:
                continue
            d = float(np.hypot(*(T[:2, 3] - p_world[:2])))
            if best[1] is None or d < best[1]:
                best = (name, d)
        return best

    def _slots(self):
        """(name, shelf, layer, facing) of every shelf facing."""
        for shelf in (f for f in self.fixtures if getattr(f, "type", "") == "shelf"):
            for layer in shelf.layers:
                for facing in layer.facings:
                    yield f"{shelf.name}/{layer.name}/{facing}", shelf, layer, facing

    def in_facing(self, facing: str | None, corners_world: np.ndarray) -> bool:
        """True when the box corners (8, 3) lie over the facing's part of the board: between the facing's
        neighbours, in front of the back panel and not beyond the board's front edge."""
        for name, shelf, layer, slot in self._slots():
            if name != facing:
                continue
            depth, width, _ = shelf.size
            t = shelf.board
            local = (
                corners_world - shelf.T_world_slot(layer.name, slot)[:3, 3]
            ) @ shelf.T_world_slot(layer.name, slot)[:3, :3]  # (8, 3) in the slot frame
            half_width = (width - 2 * t) / len(layer.facings) / 2
            x_back, x_front = (
                -depth / 2 + 1.5 * t,
                depth / 2 + t / 2,
            )  # the slot origin is t/2 behind the middle
            return bool(
                np.all(np.abs(local[:, 1]) <= half_width + OVERLAP_SLACK)
                and np.all(local[:, 0] >= x_back - OVERLAP_SLACK)
                and np.all(local[:, 0] <= x_front)
            )
        return False
