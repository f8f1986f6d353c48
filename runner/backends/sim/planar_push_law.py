"""Quasi-static pushing of a box sliding on a board: the plant's law of a product pushed by the hand.

A product pushed slowly (a few cm/s) slides with Coulomb friction against the board under its
footprint; its inertia is negligible next to that friction (it stops within v²/(2 μ_b g) ≈ 0.2 mm
at 3 cm/s), so it moves only while pushed and as far as the pusher pushes it. The motion for a
pusher displacement follows the ellipsoidal limit surface of Lynch, Maekawa & Tanie (1992):
twist ∝ (f_x, f_y, τ/c²), c = m_max/f_max of a uniform pressure over the footprint, with the
motion cone deciding between sticking and sliding at the pusher contact. This is the simulator's
plant, not the controller's model (skills/contact/ knows nothing of it).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

GRAVITY = 9.81  # [m/s^2]
BOARD_FRICTION = 0.3  # cardboard on a painted shelf board (handbook range 0.25-0.4) [-]
HAND_FRICTION = 0.3  # cardboard on the fingers' aluminium housing and pad rims [-]


class PlanarTwist(NamedTuple):
    """A planar displacement of the slider: CoM translation (2,) [m] and rotation [rad] about it."""

    translation: np.ndarray
    rotation: float


def limit_surface_length(footprint: tuple[float, float], samples: int = 40) -> float:
    """c = m_max / f_max [m] of a uniform pressure over a footprint (a, b) [m] about its centre:
    the mean distance of the footprint's points from its centre (Lynch 1992)."""
    u = (np.arange(samples) + 0.5) / samples - 0.5
    x, y = np.meshgrid(u * footprint[0], u * footprint[1])
    return float(np.mean(np.hypot(x, y)))


def _cross(r: np.ndarray, v: np.ndarray) -> float:
    return float(r[0] * v[1] - r[1] * v[0])


def wrench_twist(force: np.ndarray, r: np.ndarray, c: float) -> PlanarTwist:
    """Slider twist direction for a force (2,) applied at r (2,) from the CoM: ∝ (f, τ/c²)."""
    return PlanarTwist(np.asarray(force, float), _cross(r, force) / (c * c))


def contact_velocity(twist: PlanarTwist, r: np.ndarray) -> np.ndarray:
    """Velocity (2,) of the slider's material point at r (2,) for a twist: v + ω × r."""
    return twist.translation + twist.rotation * np.array([-r[1], r[0]])


def sticking_twist(r: np.ndarray, d_pusher: np.ndarray, c: float) -> PlanarTwist:
    """Slider displacement when the contact at r (2,) sticks to a pusher moving by d_pusher (2,) [m]."""
    x, y = r
    den = c * c + x * x + y * y
    vx = ((c * c + x * x) * d_pusher[0] + x * y * d_pusher[1]) / den
    vy = (x * y * d_pusher[0] + (c * c + y * y) * d_pusher[1]) / den
    return PlanarTwist(np.array([vx, vy]), (x * vy - y * vx) / (c * c))


def _in_cone(v: np.ndarray, a: np.ndarray, b: np.ndarray) -> bool:
    """v = α a + β b with α, β >= 0 (the convex cone spanned by the 2-vectors a and b)."""
    M = np.column_stack([a, b])
    if abs(np.linalg.det(M)) < 1e-15:
        return False
    alpha, beta = np.linalg.solve(M, v)
    return alpha >= -1e-12 and beta >= -1e-12


def _cosine(a: np.ndarray, b: np.ndarray) -> float:
    return float(a @ b) / float(np.linalg.norm(a) * np.linalg.norm(b))


def pushed_twist(
    r: np.ndarray,
    normal: np.ndarray,
    d_pusher: np.ndarray,
    c: float,
    mu_contact: float = HAND_FRICTION,
) -> PlanarTwist:
    """Slider displacement for a pusher displacement d_pusher (2,) [m] at contact r (2,), normal (2,)
    into the slider: sticking inside the motion cone, else sliding along the cone edge nearest to it."""
    n = np.asarray(normal, float) / np.linalg.norm(normal)
    t = np.array([-n[1], n[0]])
    edges = [wrench_twist(n + s * mu_contact * t, r, c) for s in (1.0, -1.0)]
    v_edges = [contact_velocity(e, r) for e in edges]
    if _in_cone(d_pusher, *v_edges):
        return sticking_twist(r, d_pusher, c)
    edge, v_edge = max(zip(edges, v_edges), key=lambda ev: _cosine(ev[1], d_pusher))
    scale = float(n @ d_pusher) / float(n @ v_edge)
    return PlanarTwist(scale * edge.translation, scale * edge.rotation)


def push_force(mass: float, mu_board: float = BOARD_FRICTION) -> float:
    """Force [N] to slide a product of mass [kg] on the board: μ_b m g (Coulomb)."""
    return mu_board * mass * GRAVITY


def tips(
    force: float,
    height: float,
    lever: float,
    reach: float,
    mass: float,
    mu_contact: float = HAND_FRICTION,
) -> bool:
    """True when a push of `force` [N] at `height` [m] above the board tips the product over its leading
    bottom edge: force (height - μ_c reach) > m g lever, with lever [m] the CoM's horizontal distance to
    that edge and reach [m] the contact's (the pusher's friction holds the face down as it would rise)."""
    return force * (height - mu_contact * reach) > mass * GRAVITY * lever


def rotation_about_z(angle: float) -> np.ndarray:
    """R_z(angle) (3, 3)."""
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
