"""Exponential reconnection of the commanded trajectory onto the planned one, eq. (4.9)."""

from typing import Literal

from pydantic import Field

from runner.config.types import PositiveFloat, StrictModel
from runner.registry import skill


@skill("reconnect")
class Reconnect:
    """q(t) = (q_l − q̂(t)) e^(−α(t−t0)) + q̂(t): converge onto a planned request (4.9)."""

    class Params(StrictModel):
        request: Literal["R4", "R5"] = Field(default="R4", description="Planned request to converge onto.")
        alpha: PositiveFloat = Field(default=3.0, description="Convergence rate α [1/s] of (4.9).")
