"""A placed product pushed across its board by the hand's shapes: one scene tick of it, and one push episode.

Each tick, the hand shapes pressing into the product's box (coal's signed distance < 0) define the
pusher: its displacement is the penetration, resolved horizontally along the mean contact normal
(the board carries any vertical push). runner.backends.sim.planar_push_law turns that into the slider's
planar motion; the product never moves farther than the hand pressed it, and it stops where its box
would enter a fixture or another product (the back wall, a side panel, a neighbour). A push whose
friction force, applied as high as the contact, beats the CoM's lever over the leading bottom edge
tilts the product about that edge, as far as the pusher advances (quasi-static: the contact
stays on the pusher); once its CoM passes over the edge it falls (runner.backends.sim.settling),
and a product let go before that rocks back onto its bottom face.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from runner.backends.sim.object_truth import box_size
from runner.backends.sim.planar_push_law import (
    BOARD_FRICTION,
    HAND_FRICTION,
    limit_surface_length,
    push_force,
    pushed_twist,
    rotation_about_z,
    tips,
)
from runner.backends.sim.settling import rocked

VERTICAL_PUSH = (
    0.7  # contact normals with a horizontal part under this [-] press down on the board only
)
# The most a product moves per scene tick [m] (0.2 m/s at 100 Hz, twice the arm's Cartesian moves): a
# deeper overlap is geometry changing under the hand, resolved over several ticks, not in one jump.
MAX_STEP = 0.002
BLOCK_BISECTIONS = (
    10  # halvings of a blocked step: the product stops within 2^-10 of it at the obstacle
)


class PushStep(NamedTuple):
    """One tick: displacement (3,) [m] and yaw [rad] the product made, force [N], blocked by, tipped,
    and the horizontal push direction (2,)."""

    moved: np.ndarray
    yaw: float
    force: float
    blocked_by: str | None
    tipped: bool
    direction: np.ndarray


NO_PUSH = PushStep(np.zeros(3), 0.0, 0.0, None, False, np.zeros(2))


def footprint(product, T_world_object: np.ndarray) -> tuple[float, float]:
    """Extents [m] of the product's box face that stands on the board (the two least vertical axes)."""
    size = box_size(product.config.geometry)
    vertical = int(np.argmax(np.abs(T_world_object[2, :3])))
    a, b = (size[i] for i in range(3) if i != vertical)
    return float(a), float(b)


def moved_pose(
    T_world_object: np.ndarray,
    com: np.ndarray,
    translation: np.ndarray,
    yaw: float,
    fraction: float = 1.0,
) -> np.ndarray:
    """T_world_object (4, 4) after `fraction` of a planar motion: yaw [rad] about the vertical through the
    CoM com (3,), then the CoM translated by translation (2,) [m]."""
    R = rotation_about_z(fraction * yaw)
    T = T_world_object.copy()
    T[:3, :3] = R @ T_world_object[:3, :3]
    T[:3, 3] = com + R @ (T_world_object[:3, 3] - com)
    T[:2, 3] += fraction * np.asarray(translation)
    return T


def pusher(contacts: list) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """(contact point (3,), horizontal unit normal (2,), pusher displacement (2,) [m]) of the pressing
    contacts, weighted by depth; None when none presses or they press straight down."""
    pressing = [c for c in contacts if c.distance < 0.0]
    if not pressing:
        return None
    w = np.array([-c.distance for c in pressing])
    point = np.average([c.p_world for c in pressing], axis=0, weights=w)
    normal = np.average([c.normal for c in pressing], axis=0, weights=w)
    horizontal = float(np.hypot(normal[0], normal[1]))
    if horizontal < VERTICAL_PUSH * float(np.linalg.norm(normal)):
        return None
    n = normal[:2] / horizontal
    depth = min(float(w.max()) * float(np.linalg.norm(normal)) / horizontal, MAX_STEP)
    return point, n, depth * n


def contact_friction(product, contacts: list) -> float:
    """Friction [-] of the deepest pressing contact: a fingertip pad's rubber (the product's sim mu) or
    the hand's housing (HAND_FRICTION)."""
    deepest = min(contacts, key=lambda c: c.distance)
    return float(product.config.sim.mu) if deepest.on_pad else HAND_FRICTION


def push_step(
    scene, product, contacts: list, board_top: float, mu_board: float = BOARD_FRICTION
) -> PushStep:
    """Move a resting `product` (runner.backends.sim.scene.Product) as the pressing hand contacts push it."""
    found = pusher(contacts)
    if found is None:
        return NO_PUSH
    point, n, d_pusher = found
    T, mu_hand = product.T_world_object, contact_friction(product, contacts)
    com = T[:3, :3] @ np.asarray(product.config.sim.com, float) + T[:3, 3]
    force = push_force(product.config.sim.mass, mu_board)
    bottom = product.corners_world()
    bottom = bottom[bottom[:, 2] <= bottom[:, 2].min() + 1e-3]
    lever, reach = (
        float(np.max((bottom[:, :2] - com[:2]) @ n)),
        float(np.max((bottom[:, :2] - point[:2]) @ n)),
    )
    height = float(point[2]) - board_top
    if tips(force, height, lever, reach, product.config.sim.mass, mu_hand):
        return tilt_step(
            product, bottom, n, float(np.linalg.norm(d_pusher)) / max(height, 1e-3), force
        )
    twist = pushed_twist(
        point[:2] - com[:2], n, d_pusher, limit_surface_length(footprint(product, T)), mu_hand
    )
    fraction, blocked = free_fraction(scene, product, com, twist)
    product.T_world_object = moved_pose(T, com, twist.translation, twist.rotation, fraction)
    moved = np.append(fraction * twist.translation, 0.0)
    return PushStep(moved, fraction * twist.rotation, force, blocked, False, n)


def tilt_step(product, bottom: np.ndarray, n: np.ndarray, angle: float, force: float) -> PushStep:
    """Tilt the product by `angle` [rad] about its leading bottom edge (bottom corners (k, 3), push
    direction n (2,)); tipped once its CoM is over that edge."""
    lead = bottom[:, :2] @ n
    pivot = bottom[lead >= lead.max() - 1e-3].mean(axis=0)
    axis = np.cross([0.0, 0.0, 1.0], [n[0], n[1], 0.0])
    T = rocked(product.T_world_object, pivot, axis / np.linalg.norm(axis), angle)
    moved = T[:3, 3] - product.T_world_object[:3, 3]
    product.T_world_object = T
    com = T[:3, :3] @ np.asarray(product.config.sim.com, float) + T[:3, 3]
    return PushStep(moved, 0.0, force, None, float((com[:2] - pivot[:2]) @ n) >= 0.0, n)


def free_fraction(scene, product, com: np.ndarray, twist) -> tuple[float, str | None]:
    """Largest fraction of the motion the product makes before its box meets an obstacle, and that obstacle."""
    T, ignore = product.T_world_object, {scene.resting_on(product)[0]}
    blocked = scene.obstacle_at(
        product, moved_pose(T, com, twist.translation, twist.rotation), ignore
    )
    if blocked is None:
        return 1.0, None
    lo, hi = 0.0, 1.0
    for _ in range(BLOCK_BISECTIONS):
        mid = 0.5 * (lo + hi)
        pose = moved_pose(T, com, twist.translation, twist.rotation, mid)
        lo, hi = (mid, hi) if scene.obstacle_at(product, pose, ignore) is None else (lo, mid)
    return lo, blocked


@dataclass
class PushEpisode:
    """One contact of the hand with a placed product, from first touch to letting go; T_start (4, 4)."""

    product: str
    T_start: np.ndarray
    start: float  # [s]
    last: float = 0.0  # time of the latest contact [s]
    placement: dict | None = None  # where a toppled product came to rest
    force: float = 0.0  # largest push force [N]
    blocked_by: str | None = None
    tipped: bool = False
    yaw: float = 0.0  # accumulated [rad]

    def add(self, step: PushStep) -> None:
        """Accumulate a tick's push."""
        self.force = max(self.force, step.force)
        self.blocked_by = step.blocked_by or self.blocked_by
        self.tipped = self.tipped or step.tipped
        self.yaw += step.yaw

    def summary(self, T_end: np.ndarray) -> dict:
        """The event data: how far [m] and along which world direction the product's origin moved."""
        d = T_end[:3, 3] - self.T_start[:3, 3]
        return {
            "product": self.product,
            "moved": float(np.hypot(d[0], d[1])),
            "dx": float(d[0]),
            "dy": float(d[1]),
            "yaw": self.yaw,
            "force": self.force,
            "blocked_by": self.blocked_by,
            "tipped": self.tipped,
        }
