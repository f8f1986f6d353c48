"""The built-in backend plugin `sim`: the embedded simulator of a cell, and of a task's cell with its stock.

Registered as `sim = "runner.backends.sim.plugin:sim_backend"` in the entry-point group
"shelfbot.backends" (and declared built-in in runner.backend_registry).
"""

from __future__ import annotations

from runner.api.scene import stage_stock
from runner.backends.sim.sim_backend import SimBackend


def sim_backend(cell, seed: int = 0) -> SimBackend:
    """The embedded simulator: soft pads, WSG-50 gripper, tactile fingers, RGB-D camera, quasi-static scene.

    cell: a runner.config.cell.CellConfig; seed: every noise stream's seed.
    """
    return SimBackend.from_cell(cell, seed=seed)


def simulated_cell(loaded, seed: int | None = None) -> SimBackend:
    """SimBackend of a task's cell (runner.config.LoadedTask) with every stock item standing in its facing.

    seed: default the task planner's seed.
    """
    seed = loaded.task.planner.seed if seed is None else seed
    return stage_stock(sim_backend(loaded.cell, seed=seed), loaded)
