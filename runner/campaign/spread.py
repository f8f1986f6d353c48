"""How far a campaign's drawn truths may lie from what the task believes.

A store's spread: each product stands up to ±xy (x, y) and ±yaw off its rough pick pose (the
true pose the visual servo has to find), perception's rough pick pose itself may be off by as
much again (the plan changes with it), and each product's true μ, β_A lie within ±FRAC of the
controller's belief. A bound left unset keeps what the task's files say.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from runner.campaign.exceptions import SpreadError


@dataclass(frozen=True)
class PlanarSpread:
    """A uniform planar pose spread: ±xy [m] in x and y, ±yaw [rad] about the vertical."""

    xy: float
    yaw: float

    def __post_init__(self) -> None:
        _check("xy", self.xy)
        _check("yaw", self.yaw)

    @staticmethod
    def from_degrees(xy: float, yaw_deg: float, name: str = "spread") -> PlanarSpread:
        """From the command line's (metres, degrees); errors name `name M` or `name DEG`."""
        _check(f"{name} M", xy)
        _check(f"{name} DEG", yaw_deg)
        return PlanarSpread(xy, math.radians(yaw_deg))

    def label(self) -> str:
        """'±1.0 cm / ±5.0°' for a person."""
        return f"±{self.xy * 100:.1f} cm / ±{math.degrees(self.yaw):.1f}°"


@dataclass(frozen=True)
class Spread:
    """pose: true pose about the rough pick pose; pick: the rough pick pose itself (world
    frame); mu: true μ and β_A within ±mu (a fraction) of the belief. None: as the files say."""

    pose: PlanarSpread | None = None
    pick: PlanarSpread | None = None
    mu: float | None = None

    def __post_init__(self) -> None:
        if self.mu is not None:
            _check("mu", self.mu)

    def to_dict(self) -> dict:
        """JSON-ready: bounds in metres and degrees, null where the files are kept."""
        return {
            "pose": _planar_dict(self.pose),
            "pick": _planar_dict(self.pick),
            "mu_fraction": self.mu,
        }


def _check(field: str, value: float) -> None:
    if not (math.isfinite(value) and value >= 0):
        raise SpreadError(field, value)


def _planar_dict(spread: PlanarSpread | None) -> dict | None:
    """A planar spread's bounds, JSON-ready: metres and degrees; None when the files are kept."""
    return None if spread is None else {"xy_m": spread.xy, "yaw_deg": math.degrees(spread.yaw)}
