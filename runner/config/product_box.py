"""Where a product stands at a job's target or pick pose, as a box in the world frame."""

from __future__ import annotations

import numpy as np

from runner.config.cell import CellConfig
from runner.config.fixture import Box, Shelf
from runner.config.object import BoxGeometry, ObjectConfig
from runner.config.task import Job, PlaceTarget, StockItem

# Objects are placed this far above the board: the release drops them a hair, and the planner
# does not have to thread a zero-clearance pocket [m].
PLACE_HOVER = 0.01
# A product may sink this far into what it stands or leans on (its support, a neighbour) before
# that counts as a collision: its faces rest on them by design [m].
CONTACT_ALLOWANCE = 0.003


def product_size(product: ObjectConfig) -> np.ndarray:
    """Extent (3,) [m] of the product; a cylinder is taken as its bounding box (conservative)."""
    g = product.geometry
    if isinstance(g, BoxGeometry):
        return np.array(g.size, float)
    return np.array([2 * g.radius, 2 * g.radius, g.height])


def product_box(name: str, product: ObjectConfig, T_object: np.ndarray, what: str = "") -> Box:
    """The product standing at T_object (frame at its bottom-face centre) as a box in T_object's frame."""
    size = product_size(product)
    T_object_centre = np.eye(4)
    T_object_centre[2, 3] = size[2] / 2
    return Box(name, T_object @ T_object_centre, size, what)


def T_world_target(cell: CellConfig, target: PlaceTarget, product: ObjectConfig) -> np.ndarray:
    """Place pose of the object frame on a shelf facing or a desk top, tilted about its y-axis (4.4.3)."""
    fixture = cell.fixture(target.fixture)
    shelf = isinstance(fixture, Shelf)
    T = fixture.T_world_slot(target.layer, target.facing) if shelf else fixture.T_world_top()
    if target.at is not None and not shelf:
        T = T @ target.at.matrix()
    c, s = np.cos(target.tilt), np.sin(target.tilt)
    tilt = np.eye(4)
    tilt[:3, :3] = [[c, 0, s], [0, 1, 0], [-s, 0, c]]
    tilt[2, 3] = (
        product_size(product)[0] / 2 * abs(s) + PLACE_HOVER
    )  # lowest edge just above the board
    return T @ tilt


def target_words(target: PlaceTarget | StockItem) -> str:
    """A target as a person names it: "facing 'b' of layer 'top' of shelf 's'", or the top of a desk."""
    if target.layer is None:
        spot = getattr(target, "at", None)  # a stock item stands in a facing, never on a top
        where = "" if spot is None else f"spot {list(spot.xyz)} on "
        return f"{where}the top of {target.fixture!r}"
    return f"facing {target.facing!r} of layer {target.layer!r} of shelf {target.fixture!r}"


def at_target(target: PlaceTarget | StockItem) -> str:
    """The target with its preposition: "in facing ..." on a shelf, "on the top of ..." elsewhere."""
    return f"{'in' if target.layer is not None else 'on'} {target_words(target)}"


def stock_words(index: int, item: StockItem) -> str:
    """A stock item as a person names it."""
    return (
        f"the stocked {item.product} (stock[{index}]) in facing {item.facing!r} of layer {item.layer!r} "
        f"of shelf {item.fixture!r}"
    )


def placed_words(job: Job) -> str:
    """The product a job placed, as a person names it."""
    return f"the {job.product} placed by job {job.name!r} {at_target(job.place)}"


def overlap_depth(a: Box, b: Box) -> float:
    """How far two boxes interpenetrate [m]: the least overlap along the 15 separating axes (<= 0: apart)."""
    Ra, Rb = a.T_world_box[:3, :3], b.T_world_box[:3, :3]
    d = b.T_world_box[:3, 3] - a.T_world_box[:3, 3]
    axes = [*Ra.T, *Rb.T, *(np.cross(u, v) for u in Ra.T for v in Rb.T)]
    depth = np.inf
    for axis in axes:
        norm = np.linalg.norm(axis)
        if norm < 1e-9:
            continue  # parallel edges: the face axes already cover this direction
        n = axis / norm
        reach = np.abs(Ra.T @ n) @ a.size / 2 + np.abs(Rb.T @ n) @ b.size / 2
        depth = min(depth, reach - abs(d @ n))
    return float(depth)
