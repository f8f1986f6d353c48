"""How near the arm's shapes come to the products in a scene tick: who must stay awake.

MuJoCo puts a product at rest to sleep (mujoco_model.SLEEP_TOLERANCE) even against an arm shape
standing still, and then sees neither the shape nor its leaving; so a product an arm shape comes
within SLEEP_MARGIN of is kept awake, and a tick with every product asleep and none near may skip
MuJoCo's steps (runner.backends.sim.mujoco_scene). Each shape is its bounding sphere, grown by its
motion over the tick; each product its bounding box where the last step began. While no step moves
the products, `Clearance` spares the exact test of the ticks whose joint motion cannot have closed
the gap the last exact test found (a bound, so the answer is the exact test's).
"""

from __future__ import annotations

from typing import NamedTuple

import mujoco
import numpy as np

from runner.backends.sim.mujoco_model import SceneModel

SLEEP_MARGIN = 0.01  # a product an arm shape comes this close to [m] is kept awake
BOUND_SLACK = 1e-6  # what the bound keeps in hand for the exact test's rounding [m]


class ShapeTargets:
    """Where the arm puts its shapes this tick: T_world_shapes (S, 4, 4), and the joint positions
    q (nq,) and hand_geometry.levers (nq,) that bound their motion (None: not known)."""

    def __init__(self, shapes, q: np.ndarray | None = None, levers=None) -> None:
        self._shapes, self.q, self.levers = shapes, q, levers

    @property
    def shapes(self) -> np.ndarray:
        """T_world_shape (S, 4, 4) [m]."""
        return self._shapes


class ArmClearance(NamedTuple):
    """Bounding-sphere radii plus contact margins [m] of the arm shapes (S,), in mocap order; the
    products' geoms (P,): their ids, their bodies' ids, the half extents (P, 3) [m] of their
    bounding boxes (a primitive's, centred on its geom) and their contact margins plus
    SLEEP_MARGIN, (P, 1) [m]."""

    arm: np.ndarray
    product_geoms: np.ndarray
    product_bodies: np.ndarray
    box_half: np.ndarray
    margin: np.ndarray

    @staticmethod
    def of(model: mujoco.MjModel, built: SceneModel) -> ArmClearance:
        """From the compiled model: each arm shape is the one geom, at the origin, of its mocap body."""
        arm = sorted(built.arm_geoms, key=lambda g: model.body_mocapid[model.geom_bodyid[g]])
        bodies = np.array(list(built.product_body.values()), dtype=int)
        g = model.body_geomadr[bodies]
        margin = model.geom_margin
        near = (margin[g] + SLEEP_MARGIN)[:, None]
        return ArmClearance(
            model.geom_rbound[arm] + margin[arm], g, bodies, model.geom_aabb[g, 3:], near
        )

    def near(self, data: mujoco.MjData, start: np.ndarray, end: np.ndarray) -> np.ndarray:
        """Which products (P,) bool an arm shape moving from `start` to `end` (S, 3) [m] over the
        tick comes within SLEEP_MARGIN of."""
        g = self.product_geoms
        # The shapes' centres in each product's geom frame (P, S, 3), beyond its box by `outside`
        # (formed in place: the same element-wise operations).
        outside = np.matmul(
            start - data.geom_xpos[g][:, None, :], data.geom_xmat[g].reshape(-1, 3, 3)
        )
        np.abs(outside, out=outside)
        outside -= self.box_half[:, None, :]
        np.maximum(outside, 0.0, out=outside)
        outside *= outside
        travel = end - start
        within = self.arm + np.sqrt(np.add.reduce(travel * travel, axis=1)) + self.margin  # (P, S)
        within *= within
        return (np.add.reduce(outside, axis=2) <= within).any(axis=1)

    def slack(self, data: mujoco.MjData, at: np.ndarray) -> float:
        """How much farther [m] than the near distance shapes at rest `at` (S, 3) [m] are from every
        product's box: the least distance minus the shape's radius and the margins (inf: none)."""
        g = self.product_geoms
        if not len(g):
            return np.inf
        local = np.matmul(at - data.geom_xpos[g][:, None, :], data.geom_xmat[g].reshape(-1, 3, 3))
        outside = np.maximum(np.abs(local) - self.box_half[:, None, :], 0.0)
        gap = np.sqrt(np.add.reduce(outside * outside, axis=2)) - self.arm - self.margin
        return float(gap.min())


class Clearance:
    """The gap (slack [m], ArmClearance.slack) the last exact test found at the joint positions q
    (nq,), for the ticks after it while no step moves a product (reset() when one does).

    Every shape centre moves at most levers @ |q - q_ref| [m] (hand_geometry.levers) from where it
    was: a tick from q_a to q_b, both within b_a and b_b of q_ref, starts at most b_a closer and
    travels at most b_a + b_b, so none comes near while 2 b_a + b_b stays below the slack."""

    def __init__(self) -> None:
        self.reset()

    def reset(self) -> None:
        """No gap known: the next tick runs the exact test."""
        self._q: np.ndarray | None = None
        self._levers: np.ndarray | None = None
        self._slack, self._moved = -np.inf, 0.0

    def found(self, q: np.ndarray, levers: np.ndarray | None, slack: float) -> None:
        """The exact test found none near with shapes at rest at q (nq,), `slack` [m] to spare."""
        if levers is None:
            return self.reset()
        self._q, self._levers, self._slack, self._moved = q, levers, slack, 0.0

    def holds(self, q: np.ndarray | None) -> bool:
        """True when a tick from the last one's q to `q` (nq,) brings no shape near a product."""
        if self._q is None or q is None:
            return False
        moved = float(np.abs(q - self._q) @ self._levers)
        if 2.0 * self._moved + moved + BOUND_SLACK >= self._slack:
            return False
        self._moved = moved
        return True
