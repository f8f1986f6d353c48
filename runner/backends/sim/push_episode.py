"""One contact episode of the arm with a free product, from first touch until it rests again.

MuJoCo does the pushing (runner.backends.sim.mujoco_scene): the arm's shapes are kinematic bodies,
the product slides, turns, tilts, shoves a neighbour or falls as its contacts make it. The
episode only keeps the numbers its "push" event reports: where the product started, the largest
normal force the arm put on it, the first other body it met besides its support (blocked_by).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass
class PushEpisode:
    """One contact of the arm with a placed product; T_start (4, 4), start [s], its support."""

    product: str
    T_start: np.ndarray
    start: float  # [s]
    support: str | None = None
    last: float = 0.0  # time of the latest arm contact [s]
    force: float = 0.0  # largest normal force of an arm contact [N]
    blocked_by: str | None = None
    by: str | None = None  # the arm link that touched it first
    tilt: float = 0.0  # the largest tilt [rad] while the arm touched it

    def add(self, now: float, link: str, force: float, tilt: float) -> None:
        """An arm contact of `link` with normal force [N] at `now` [s], the product tilted [rad]."""
        self.last, self.by = now, self.by or link
        self.force, self.tilt = max(self.force, force), max(self.tilt, tilt)

    def met(self, other: str) -> None:
        """The product touches `other` (not the arm): blocked by it unless it is its support."""
        if other != self.support and self.blocked_by is None:
            self.blocked_by = other

    def summary(self, T_end: np.ndarray, tipped: bool) -> dict:
        """The event data: how far [m] and along which world direction the product's origin moved,
        and the yaw [rad] it made about the vertical."""
        d = T_end[:3, 3] - self.T_start[:3, 3]
        R = T_end[:3, :3] @ self.T_start[:3, :3].T
        return {
            "product": self.product,
            "moved": float(np.hypot(d[0], d[1])),
            "dx": float(d[0]),
            "dy": float(d[1]),
            "yaw": math.atan2(float(R[1, 0]), float(R[0, 0])),
            "force": self.force,
            "blocked_by": self.blocked_by,
            "tipped": tipped,
            "by": self.by,
        }
