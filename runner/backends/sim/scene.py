"""The cell's products: resting on the tray and shelves, picked when the fingers close, placed on release.

A product rests on the highest support (a fixture's collision box) under its centre. It is
picked when the pads close on it (the grasp origin inside the product, the opening below
its thickness along the grasp axis); while it still touches its support the support
carries it and the in-hand physics are frozen. On release it settles on the support under
it: upright placements are snapped onto the support, tilted ones (beyond `tilt_tolerance`)
fall over; the facing of the nearest shelf slot and the offset from it are reported.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from runner.backends.sim.in_hand_object import InHandPose
from runner.backends.sim.object_truth import box_corners, box_size

CONTACT_GAP = 0.002  # a product this close above a support [m] rests on it


@dataclass
class Product:
    """A product of the scene; T_world_object (4,4) [m]; T_object_grasp set while it is held."""

    name: str
    config: object  # runner.config.object.ObjectConfig
    T_world_object: np.ndarray
    T_object_grasp: np.ndarray | None = None

    def corners_world(self, T_world_object: np.ndarray | None = None) -> np.ndarray:
        """Bounding-box corners in the world frame. Shape (8, 3)."""
        T = self.T_world_object if T_world_object is None else T_world_object
        return box_corners(box_size(self.config.geometry)) @ T[:3, :3].T + T[:3, 3]


class Placement(NamedTuple):
    """Where a released product came to rest: support, tilt [rad], nearest facing and offset [m]."""

    product: str
    support: str | None
    tilt: float
    upright: bool
    facing: str | None
    offset: float | None
    on_facing: bool


def _near(product: Product, p_world: np.ndarray, margin: float = 0.005) -> bool:
    """False when p_world [m] lies beyond the sphere around the product's box grown by margin [m]
    (then it is outside the box, and graspable() need not transform into the product frame)."""
    size = box_size(product.config.geometry)
    centre = product.T_world_object[:3, :3] @ np.array([0.0, 0.0, size[2] / 2.0]) + product.T_world_object[:3, 3]
    return float(np.linalg.norm(p_world - centre)) <= float(np.linalg.norm(size)) / 2.0 + margin * math.sqrt(3.0)


def _rz(theta: float) -> np.ndarray:
    T = np.eye(4)
    c, s = math.cos(theta), math.sin(theta)
    T[:2, :2] = [[c, -s], [s, c]]
    return T


class Scene:
    """Products among the cell's fixtures (runner.config.cell.CellConfig.fixtures)."""

    def __init__(self, fixtures: list, products: list[Product], tilt_tolerance: float = 0.15,
                 facing_tolerance: float = 0.02) -> None:
        self.fixtures = fixtures
        self.boxes = [box for f in fixtures for box in f.collision_boxes()]
        # The boxes stand still: their inverse rotations and origins, stacked for support_under.
        self._R_box_world = np.array([b.T_world_box[:3, :3].T for b in self.boxes]).reshape(-1, 3, 3)
        self._p_world_box = np.array([b.T_world_box[:3, 3] for b in self.boxes]).reshape(-1, 3)
        self._half_xy = np.array([np.asarray(b.size[:2], float) / 2.0 for b in self.boxes]).reshape(-1, 2)
        self._tops = np.array([b.T_world_box[2, 3] + b.size[2] / 2.0 for b in self.boxes])
        self.products = {p.name: p for p in products}
        self.tilt_tolerance, self.facing_tolerance = tilt_tolerance, facing_tolerance

    # -- supports -------------------------------------------------------------------------
    def support_under(self, xy: np.ndarray, below: float) -> tuple[str | None, float]:
        """Highest box top [m] under the world point xy whose top is at or below `below` [m]."""
        best: tuple[str | None, float] = (None, -math.inf)
        if not self.boxes:
            return best
        offset = np.zeros((len(self.boxes), 3))  # the point at each box's height, from its origin
        offset[:, :2] = np.asarray(xy[:2], float) - self._p_world_box[:, :2]
        local = np.einsum("bij,bj->bi", self._R_box_world, offset)[:, :2]  # (B, 2) in each box frame
        inside = np.all(np.abs(local) <= self._half_xy, axis=1) & (self._tops <= below + CONTACT_GAP)
        for i in np.flatnonzero(inside):
            if self._tops[i] > best[1]:
                best = (self.boxes[i].name, float(self._tops[i]))
        return best

    def resting(self, product: Product, T_world_object: np.ndarray) -> bool:
        """True when the product's lowest corner touches the support under its centre."""
        corners = product.corners_world(T_world_object)
        _, top = self.support_under(T_world_object[:3, 3], float(corners[:, 2].max()))
        return float(corners[:, 2].min()) - top <= CONTACT_GAP

    # -- picking --------------------------------------------------------------------------
    def graspable(self, T_world_grasp: np.ndarray, width: float) -> Product | None:
        """A free product the pads close on: grasp origin inside it, thickness along z_grasp >= width."""
        for product in self.products.values():
            if product.T_object_grasp is not None or not _near(product, T_world_grasp[:3, 3]):
                continue
            T_object_grasp = np.linalg.solve(product.T_world_object, T_world_grasp)
            inside = product.config.geometry.contains(T_object_grasp[:3, 3].tolist(), margin=0.005)
            thickness = float(np.abs(T_object_grasp[:3, 2]) @ box_size(product.config.geometry))
            if inside and thickness >= width:
                return product
        return None

    def pick(self, product: Product, T_world_grasp: np.ndarray) -> np.ndarray:
        """Start holding `product`; returns T_object_grasp (4,4) as the fingers found it."""
        product.T_object_grasp = np.linalg.solve(product.T_world_object, T_world_grasp)
        return product.T_object_grasp

    def held_pose(self, product: Product, T_world_grasp: np.ndarray, in_hand: InHandPose) -> np.ndarray:
        """T_world_object of a held product that slid to `in_hand` in the fingers. Shape (4, 4)."""
        T_slip = _rz(in_hand.theta)
        T_slip[:2, 3] = (in_hand.x, in_hand.y)
        return T_world_grasp @ T_slip @ np.linalg.inv(product.T_object_grasp)

    # -- placing --------------------------------------------------------------------------
    def place(self, product: Product, T_world_object: np.ndarray) -> Placement:
        """Release `product` at T_world_object: settle it on the support below and report."""
        product.T_object_grasp = None
        z_axis = T_world_object[:3, 2]
        tilt = math.acos(max(-1.0, min(1.0, float(z_axis[2]))))
        corners = product.corners_world(T_world_object)
        support, top = self.support_under(T_world_object[:3, 3], float(corners[:, 2].max()))
        settled = T_world_object.copy()
        upright = tilt <= self.tilt_tolerance
        if upright:  # snapped upright onto the support, keeping its yaw
            x_axis = T_world_object[:3, 0]
            settled = _rz(math.atan2(x_axis[1], x_axis[0]))
            settled[:3, 3] = T_world_object[:3, 3]
        settled[2, 3] += (top if support else 0.0) - float(product.corners_world(settled)[:, 2].min())
        product.T_world_object = settled
        facing, offset = self.nearest_facing(settled[:3, 3])
        return Placement(product.name, support, tilt, upright, facing, offset,
                         upright and offset is not None and offset <= self.facing_tolerance)

    def nearest_facing(self, p_world: np.ndarray) -> tuple[str | None, float | None]:
        """Nearest shelf slot 'shelf/layer/facing' at this height and the horizontal offset from it [m]."""
        best: tuple[str | None, float | None] = (None, None)
        for shelf in (f for f in self.fixtures if getattr(f, "type", "") == "shelf"):
            for layer in shelf.layers:
                for facing in layer.facings:
                    T = shelf.T_world_slot(layer.name, facing)
                    if abs(T[2, 3] - p_world[2]) > 0.01:
                        continue
                    d = float(np.hypot(*(T[:2, 3] - p_world[:2])))
                    if best[1] is None or d < best[1]:
                        best = (f"{shelf.name}/{layer.name}/{facing}", d)
        return best
