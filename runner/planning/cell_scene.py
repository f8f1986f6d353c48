"""Adapters from the config models (cell, products, task) to planner inputs, in the robot base frame."""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np

from runner.config.cell import CellConfig
from runner.config.fixture import Box
from runner.config.object import Grasp, ObjectConfig
from runner.config.product_box import (
    PLACE_HOVER,
    T_world_target,
    placed_words,
    product_box,
    product_size,
    stock_words,
)
from runner.config.task import Job, StockItem
from runner.world import HeldObject

__all__ = [
    "PLACE_HOVER",
    "T_world_target",
    "product_box",
    "product_size",
]  # re-exported for the planners

# Extra finger opening on each side while approaching a product [m].
APPROACH_MARGIN = 0.015


def T_base_world(cell: CellConfig) -> np.ndarray:
    """Inverse of the robot base pose: maps world-frame poses into the planner's base frame."""
    return np.linalg.inv(cell.robot.base.matrix())


def fixture_boxes(cell: CellConfig) -> list[Box]:
    """Every fixture's collision boxes, in the base frame."""
    T = T_base_world(cell)
    return [
        b._replace(T_world_box=T @ b.T_world_box)
        for f in cell.fixtures
        for b in f.collision_boxes()
    ]


def stock_boxes(
    cell: CellConfig, stock: Iterable[StockItem], library: dict[str, ObjectConfig]
) -> list[Box]:
    """Products already standing in facings, as obstacles in the base frame."""
    T = T_base_world(cell)
    boxes = []
    for i, item in enumerate(stock):
        T_slot = cell.fixture(item.fixture).T_world_slot(item.layer, item.facing)
        words = stock_words(i, item)
        boxes.append(
            product_box(f"stock{i}/{item.product}", library[item.product], T @ T_slot, words)
        )
    return boxes


def placed_box(cell: CellConfig, job: Job, product: ObjectConfig) -> Box:
    """The product an earlier job placed at its target, as an obstacle in the base frame."""
    T = T_base_world(cell) @ T_world_target(cell, job.place, product)
    return product_box(f"placed/{job.name}", product, T, placed_words(job))


def resting_box(product: ObjectConfig, T_base_object: np.ndarray) -> Box:
    """The product to pick, standing at its rough pick pose (base frame)."""
    return product_box(
        f"pick/{product.name}", product, T_base_object, f"the {product.name} to pick"
    )


def approach_opening(product: ObjectConfig, grasp: Grasp, cell: CellConfig) -> float:
    """Each finger's opening from centre on the approach: closed on the product plus
    APPROACH_MARGIN, at most the gripper's half width [m]."""
    opening = finger_opening(product, grasp.pose.matrix()) + APPROACH_MARGIN
    return min(opening, cell.gripper.max_width / 2)


def finger_opening(product: ObjectConfig, T_object_grasp: np.ndarray) -> float:
    """Each finger's opening from centre when closed on the product: half its extent along grasp z [m]."""
    z = T_object_grasp[:3, 2]
    return float(np.abs(z) @ product_size(product) / 2)


def held_object(product: ObjectConfig, grasp: Grasp) -> HeldObject:
    """The product as held with `grasp` (the controller's CoM estimate, never the sim truth)."""
    T_object_grasp = grasp.pose.matrix()
    return HeldObject(
        product.name,
        product_size(product),
        np.linalg.inv(T_object_grasp),
        np.array(product.com, float),
        finger_opening(product, T_object_grasp),
    )
