"""The default backend of `shelfbot run`: the embedded simulator, and each job's product put on the tray.

The task's pick poses may overlap (each job is planned on its own), so a job's product enters
the scene only when that job starts; placed products stay where the physics left them.
"""

from __future__ import annotations

import numpy as np

from runner.backends.sim.sim_backend import SimBackend
from runner.config import LoadedTask
from runner.config.task import Job


def simulated_cell(loaded: LoadedTask, seed: int | None = None) -> SimBackend:
    """SimBackend of the task's cell with every stock item standing in its facing."""
    task, cell = loaded.task, loaded.cell
    backend = SimBackend.from_cell(cell, seed=task.planner.seed if seed is None else seed)
    for i, item in enumerate(task.stock):
        T = cell.fixture(item.fixture).T_world_slot(item.layer, item.facing)
        backend.add_product(f"stock{i}/{item.product}", loaded.products[item.product], T)
    return backend


class ProductStager:
    """Puts a job's product where it really stands (the rough pick pose times an optional error).

    errors: per job name, T_rough_true (4,4), overriding the job's own `sim_offset` — visual
    servoing is there to find the difference.
    Products are named after their job. Backends without a scene (real cells) are left alone.
    """

    def __init__(self, loaded: LoadedTask, errors: dict[str, np.ndarray] | None = None) -> None:
        self.loaded, self.errors = loaded, dict(errors or {})

    def __call__(self, backend, job: Job) -> None:
        if getattr(backend, "scene", None) is None or job.name in backend.scene.products:
            return
        own = job.sim_offset.matrix() if job.sim_offset is not None else np.eye(4)
        error = self.errors.get(job.name, own)
        backend.add_product(job.name, self.loaded.products[job.product], job.pick.matrix() @ error)
