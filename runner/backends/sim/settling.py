"""How a released, knocked or pushed product comes to rest, as MuJoCo moves it: watched until still.

Nothing here moves a product: MuJoCo's contacts do (runner.backends.sim.mujoco_scene). A product
the fingers let go of, or the hand stopped touching, is watched every scene tick until its
velocity stays below REST_SPEED and REST_SPIN for REST_TICKS ticks (or SETTLE_TIMEOUT passed);
then the words for its rest are read off its pose and its contacts: upright on its bottom face,
leaning on what it touches besides its support, or fallen. The thesis' tilted P_B (4.4.3) rests
against its neighbourhood; what it leans on is MuJoCo's answer, not a tolerance.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

FLAT = 0.01  # a product this close to upright [rad] rests on its bottom face
LYING = 0.05  # a product this close to horizontal [rad] (or past it) lies on a side face
REST_SPEED = 0.003  # below this speed of its origin [m/s] ...
REST_SPIN = 0.03  # ... and this angular speed [rad/s] a product is still
REST_TICKS = 5  # still for this many scene ticks in a row: at rest
SETTLE_TIMEOUT = 3.0  # a product still moving this long after it was let go is reported anyway [s]

UPRIGHT, LEANING, FALLEN = "upright", "leaning", "fallen"


def tilt_of(T_world_object: np.ndarray) -> float:
    """Angle between the object's z-axis and the world's vertical [rad]."""
    return math.acos(max(-1.0, min(1.0, float(T_world_object[2, 2]))))


def rest_state(tilt: float, leaning_on: str | None) -> str:
    """UPRIGHT within FLAT of vertical; LEANING when tilted against something; else, or lying on a
    side face (within LYING of horizontal) whatever it touches, FALLEN."""
    if tilt <= FLAT:
        return UPRIGHT
    lying = tilt >= math.pi / 2 - LYING
    return LEANING if leaning_on is not None and not lying else FALLEN


@dataclass
class Settling:
    """A product MuJoCo moves freely since `since` [s], watched until it is still."""

    product: str
    since: float
    release_tilt: float = 0.0  # its tilt when let go [rad]
    still: int = 0  # consecutive still ticks

    def update(self, v_world: np.ndarray, w_world: np.ndarray, now: float) -> bool:
        """Count a tick with velocity v_world [m/s] and w_world [rad/s] (3,); True once at rest."""
        slow = float(np.linalg.norm(v_world)) < REST_SPEED
        self.still = self.still + 1 if slow and float(np.linalg.norm(w_world)) < REST_SPIN else 0
        return self.still >= REST_TICKS or now - self.since >= SETTLE_TIMEOUT
