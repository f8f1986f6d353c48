"""A spot on the tray's top is judged on its own: a product standing on the neighbouring spot of
tasks/remove_expired.yaml is outside it, the product on it inside."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from runner.config import ConfigLoader
from runner.config.product_box import T_world_target, product_size
from runner.execution.placement_observation import target_area
from runner.registry import SkillRegistry

REPO = Path(__file__).resolve().parents[2]


def footprint(T_world_object: np.ndarray, size: np.ndarray) -> np.ndarray:
    """The four bottom corners (4, 3) of a product standing at T_world_object [m]."""
    corners = np.array(
        [[sx * size[0] / 2, sy * size[1] / 2, 0.0, 1.0] for sx in (-1, 1) for sy in (-1, 1)]
    )
    return (corners @ T_world_object.T)[:, :3]


def test_each_spot_holds_its_own_product_and_not_its_neighbours():
    loaded = ConfigLoader(SkillRegistry.default()).load_task(REPO / "tasks" / "remove_expired.yaml")
    standing = {
        job.name: footprint(
            T_world_target(loaded.cell, job.place, loaded.products[job.product]),
            product_size(loaded.products[job.product]),
        )
        for job in loaded.task.jobs
    }
    for job in loaded.task.jobs:
        area = target_area(loaded.cell, job.place, loaded.products[job.product])
        assert area.facing is None
        for other, corners in standing.items():
            assert area.contains(corners) == (other == job.name), (job.name, other)


def test_a_product_a_little_off_its_spot_is_still_on_it():
    loaded = ConfigLoader(SkillRegistry.default()).load_task(REPO / "tasks" / "remove_expired.yaml")
    job = loaded.task.jobs[1]
    product = loaded.products[job.product]
    T = T_world_target(loaded.cell, job.place, product)
    T[:3, 3] += [0.012, 0.0, 0.0]  # where the simulator left P_B after the release
    assert target_area(loaded.cell, job.place, product).contains(
        footprint(T, product_size(product))
    )
