"""`GroundTruth`: the optional capability of a backend that knows where its products really are.

A simulator knows the pose of every product; a real cell does not. The executor asks a backend
that has this capability for the truth after each placement inspection and reports it beside the
camera's verdict (`verdict_matches_truth`), never feeding it to the verdict. A backend without it
reports no ground truth. Poses are T_world_object (4, 4) [m]: the world frame of the cell, the
object frame at the product's bottom-face centre, x out of its label face.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np


@dataclass(frozen=True)
class TrueRest:
    """Where a product really is: T_world_object (4, 4) [m], still held by the fingers or not, and
    the simulator's own words for its rest (its support, "upright" / "leaning" / "fallen", what it
    leans on; None where the backend does not say)."""

    product: str
    T_world_object: np.ndarray
    held: bool
    support: str | None = None
    state: str | None = None
    leaning_on: str | None = None


@runtime_checkable
class GroundTruth(Protocol):
    """A backend that can say where a product really is (a simulator)."""

    def true_product_pose(self, name: str) -> np.ndarray:
        """T_world_object (4, 4) [m] of the product instance `name`."""
        ...

    def true_rest(self, name: str) -> TrueRest:
        """The product instance `name`: its true pose, whether it is held, how it rests."""
        ...


def ground_truth_of(backend: object) -> GroundTruth | None:
    """The backend as a GroundTruth, None when it has not got the capability."""
    return backend if isinstance(backend, GroundTruth) else None
