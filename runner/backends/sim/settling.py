"""How a released (or toppled) product comes to rest on the board under it: upright, leaning, or fallen.

A box let go tilted touches the board with its lowest edge and rocks about it, quasi-statically
(the drop is a few millimetres): if its true CoM projects on the inner side of that edge, gravity
turns it back onto its bottom face (upright); if beyond, it keeps falling about the edge until it
meets a neighbour, a side panel or the back wall (leaning on it, the lean held by gravity), or it
lies on its face (fallen). The thesis' tilted P_B (4.4.3) rests against its neighbourhood; what it
leans on, if anything, is this geometry's answer, not a tolerance.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

FLAT = 0.005  # a product this close to upright [rad] already rests on its bottom face
FALL_STEP = 0.01  # angle step of the fall about the pivot edge while looking for a support [rad]
EDGE = 1e-5  # corners within this of the lowest one form the pivot edge (else it is one corner) [m]

UPRIGHT, LEANING, FALLEN = "upright", "leaning", "fallen"


class Rest(NamedTuple):
    """Where the product came to rest: T_world_object (4, 4), state, what it leans on, tilt [rad]."""

    T_world_object: np.ndarray
    state: str
    leaning_on: str | None
    tilt: float


def tilt_of(T_world_object: np.ndarray) -> float:
    """Angle between the object's z-axis and the world's vertical [rad]."""
    return math.acos(max(-1.0, min(1.0, float(T_world_object[2, 2]))))


def rotation_about(axis: np.ndarray, angle: float) -> np.ndarray:
    """Rodrigues rotation (3, 3) by `angle` [rad] about the unit `axis` (3,)."""
    k = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    return np.eye(3) + math.sin(angle) * k + (1.0 - math.cos(angle)) * (k @ k)


def rocked(
    T_world_object: np.ndarray, pivot: np.ndarray, axis: np.ndarray, angle: float
) -> np.ndarray:
    """T_world_object (4, 4) turned by `angle` [rad] about the line through pivot (3,) along axis (3,)."""
    R = rotation_about(axis, angle)
    T = T_world_object.copy()
    T[:3, :3] = R @ T_world_object[:3, :3]
    T[:3, 3] = pivot + R @ (T_world_object[:3, 3] - pivot)
    return T


def yaw_only(T_world_object: np.ndarray) -> np.ndarray:
    """The upright pose with the same yaw and origin. Shape (4, 4)."""
    x = T_world_object[:3, 0]
    yaw = math.atan2(x[1], x[0])
    T = np.eye(4)
    T[:2, :2] = [[math.cos(yaw), -math.sin(yaw)], [math.sin(yaw), math.cos(yaw)]]
    T[:3, 3] = T_world_object[:3, 3]
    return T


def lean_axes(T_world_object: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(u, a): horizontal unit direction the top leans to (3,), and the axis (3,) about which a turn
    by a positive angle leans it further (z_world × u)."""
    z = T_world_object[:3, 2]
    u = np.array([z[0], z[1], 0.0]) / math.hypot(z[0], z[1])
    return u, np.cross([0.0, 0.0, 1.0], u)


def pivot_edge(corners: np.ndarray) -> np.ndarray:
    """Midpoint (3,) of the lowest corners of a box's corners (8, 3) [m]: the edge (or corner) it stands on."""
    low = corners[corners[:, 2] <= corners[:, 2].min() + EDGE]
    return low.mean(axis=0)


def settle(scene, product, T_world_object: np.ndarray, support: str | None) -> Rest:
    """Rest pose of `product` (runner.backends.sim.scene.Product) let go at T_world_object (4, 4), its lowest
    corner already on the board of `support`: rocked back upright, leaning on what it meets, or lying."""
    tilt = tilt_of(T_world_object)
    if tilt <= FLAT:
        return Rest(yaw_only(T_world_object), UPRIGHT, None, 0.0)
    u, axis = lean_axes(T_world_object)
    pivot = pivot_edge(product.corners_world(T_world_object))
    com = T_world_object[:3, :3] @ np.asarray(product.config.sim.com, float) + T_world_object[:3, 3]
    if float((com - pivot) @ u) < 0.0:  # CoM on the inner side of the edge: gravity turns it back
        return Rest(yaw_only(rocked(T_world_object, pivot, axis, -tilt)), UPRIGHT, None, 0.0)
    return fall(scene, product, T_world_object, pivot, axis, support)


def fall(
    scene,
    product,
    T_world_object: np.ndarray,
    pivot: np.ndarray,
    axis: np.ndarray,
    support: str | None,
) -> Rest:
    """Turn the product about the pivot edge until it meets something (leaning) or lies on its face."""
    ignore = {support} if support else set()
    hit = scene.obstacle_at(product, T_world_object, ignore)
    if hit is not None:
        return Rest(T_world_object, LEANING, hit, tilt_of(T_world_object))
    remaining = math.pi / 2 - tilt_of(T_world_object)
    steps = max(1, math.ceil(remaining / FALL_STEP))
    last = T_world_object
    for k in range(1, steps + 1):
        T = rocked(T_world_object, pivot, axis, remaining * k / steps)
        hit = scene.obstacle_at(product, T, ignore)
        if hit is not None:
            return Rest(last, LEANING, hit, tilt_of(last))
        last = T
    return Rest(last, FALLEN, None, tilt_of(last))
