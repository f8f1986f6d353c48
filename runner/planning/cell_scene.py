"""Adapters from the config models (cell, products, task) to planner inputs, in the robot base frame."""

from __future__ import annotations

from typing import Iterable

import numpy as np

from runner.config.cell import CellConfig
from runner.config.fixture import Box, Shelf
from runner.config.object import BoxGeometry, Grasp, ObjectConfig
from runner.config.task import StockItem, Target
from runner.world import HeldObject

# Objects are placed this far above the board: the release drops them a hair, and the planner
# does not have to thread a zero-clearance pocket [m].
PLACE_HOVER = 0.01
# Extra finger opening on each side while approaching a product [m].
APPROACH_MARGIN = 0.015


def product_size(product: ObjectConfig) -> np.ndarray:
    """Extent (3,) [m] of the product; a cylinder is taken as its bounding box (conservative)."""
    g = product.geometry
    if isinstance(g, BoxGeometry):
        return np.array(g.size, float)
    return np.array([2 * g.radius, 2 * g.radius, g.height])


def product_box(name: str, product: ObjectConfig, T_base_object: np.ndarray) -> Box:
    """The product standing at T_base_object (frame at its bottom-face centre) as an obstacle box."""
    size = product_size(product)
    T_object_centre = np.eye(4)
    T_object_centre[2, 3] = size[2] / 2
    return Box(name, T_base_object @ T_object_centre, size)


def T_base_world(cell: CellConfig) -> np.ndarray:
    """Inverse of the robot base pose: maps world-frame poses into the planner's base frame."""
    return np.linalg.inv(cell.robot.base.matrix())


def fixture_boxes(cell: CellConfig) -> list[Box]:
    """Every fixture's collision boxes, in the base frame."""
    T = T_base_world(cell)
    return [Box(b.name, T @ b.T_world_box, b.size) for f in cell.fixtures for b in f.collision_boxes()]


def T_world_target(cell: CellConfig, target: Target, product: ObjectConfig) -> np.ndarray:
    """Place pose of the object frame on a shelf facing or a desk top, tilted about its y-axis (4.4.3)."""
    fixture = cell.fixture(target.fixture)
    T = fixture.T_world_slot(target.layer, target.facing) if isinstance(fixture, Shelf) else fixture.T_world_top()
    c, s = np.cos(target.tilt), np.sin(target.tilt)
    tilt = np.eye(4)
    tilt[:3, :3] = [[c, 0, s], [0, 1, 0], [-s, 0, c]]
    tilt[2, 3] = product_size(product)[0] / 2 * abs(s) + PLACE_HOVER  # lowest edge just above the board
    return T @ tilt


def stock_boxes(cell: CellConfig, stock: Iterable[StockItem], library: dict[str, ObjectConfig]) -> list[Box]:
    """Products already standing in facings, as obstacles in the base frame."""
    T = T_base_world(cell)
    boxes = []
    for i, item in enumerate(stock):
        T_slot = cell.fixture(item.fixture).T_world_slot(item.layer, item.facing)
        boxes.append(product_box(f"stock{i}/{item.product}", library[item.product], T @ T_slot))
    return boxes


def finger_opening(product: ObjectConfig, T_object_grasp: np.ndarray) -> float:
    """Each finger's opening from centre when closed on the product: half its extent along grasp z [m]."""
    z = T_object_grasp[:3, 2]
    return float(np.abs(z) @ product_size(product) / 2)


def held_object(product: ObjectConfig, grasp: Grasp) -> HeldObject:
    """The product as held with `grasp` (the controller's CoM estimate, never the sim truth)."""
    T_object_grasp = grasp.pose.matrix()
    return HeldObject(product.name, product_size(product), np.linalg.inv(T_object_grasp),
                      np.array(product.com, float), finger_opening(product, T_object_grasp))
