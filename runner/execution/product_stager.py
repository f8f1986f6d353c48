"""Each job's product put into a simulated scene when the job starts, and the task's stock before the first.

The task's pick poses may overlap (each job is planned on its own), so a job's product enters
the scene only when that job starts; placed products stay where the physics left them. Only a
backend with a scene the runner fills (`runner.api.backend.SceneBackend`) is staged; a real
cell's products are already there.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from runner.api.backend import Backend, BackendFactory, SceneBackend
from runner.config import LoadedTask
from runner.config.task import Job


def stage_stock(backend: Backend, loaded: LoadedTask) -> Backend:
    """The task's stock standing in its facings (items named `stock<i>/<product>`) on a SceneBackend."""
    if isinstance(backend, SceneBackend):
        cell = loaded.cell
        for i, item in enumerate(loaded.task.stock):
            T = cell.fixture(item.fixture).T_world_slot(item.layer, item.facing)
            backend.add_product(f"stock{i}/{item.product}", loaded.products[item.product], T)
    return backend


def sim_offset(job: Job) -> np.ndarray:
    """T_rough_true (4, 4) of a job's product on a simulator: its `sim_offset`, else identity."""
    return job.sim_offset.matrix() if job.sim_offset is not None else np.eye(4)


def task_backend(factory: BackendFactory) -> Callable[[LoadedTask], Backend]:
    """The backend of a task from a plugin's factory: its cell, the planner's seed, the stock staged."""
    return lambda loaded: stage_stock(factory(loaded.cell, seed=loaded.task.planner.seed), loaded)


class ProductStager:
    """Puts a job's product where it really stands (the rough pick pose times an optional error).

    errors: per job name, T_rough_true (4,4), overriding the job's own `sim_offset` — visual
    servoing is there to find the difference.
    Products are named after their job.
    """

    def __init__(self, loaded: LoadedTask, errors: dict[str, np.ndarray] | None = None) -> None:
        self.loaded, self.errors = loaded, dict(errors or {})

    def __call__(self, backend: Backend, job: Job) -> None:
        if not isinstance(backend, SceneBackend) or backend.has_product(job.name):
            return
        error = self.errors.get(job.name, sim_offset(job))
        backend.add_product(job.name, self.loaded.products[job.product], job.pick.matrix() @ error)
