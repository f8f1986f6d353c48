"""The products the sim-driver's "operator" puts into the pick tray, one after the other.

The embedded run stages a job's product when the job starts (runner.execution.product_stager):
the task's pick poses may overlap, and a neighbour in view confuses the visual servo. A served
simulator does not know when a client's job starts, so it stages the first product at once and
each next one when the one before has come to rest somewhere ("place" event naming it): placed
on its shelf, or set back down after a failure. A job that never picks its product leaves the
next one unstaged (that job's failure then repeats as the next job's; the report says so).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np


class QueuedProduct(NamedTuple):
    """One product to stage: its scene name (the job's), its config, T_world_object (4, 4) [m]."""

    name: str
    product: object  # runner.config.object.ObjectConfig
    T_world_object: np.ndarray


class TrayQueue:
    """Stages `products` in order into a SimBackend's scene (`update` on every scene change)."""

    def __init__(self, products: list[QueuedProduct]) -> None:
        self.waiting = list(products)
        self.current: str | None = None

    def update(self, sim) -> None:
        """Stage the next product when none is staged yet or the current one came to rest."""
        if self.waiting and (self.current is None or self._rested(sim, self.current)):
            name, product, T_world_object = self.waiting.pop(0)
            sim.add_product(name, product, T_world_object)
            self.current = name

    @staticmethod
    def _rested(sim, name: str) -> bool:
        return any(e.kind == "place" and e.data.get("product") == name for e in sim.events())
