"""Execute one planned request of the chain (4.5) as planned."""

from typing import Literal

from pydantic import Field

from runner.config.types import StrictModel
from runner.registry import skill


@skill("planned_move")
class PlannedMove:
    """Follow a planned request's timed joint trajectory (R1: to the rough pre-grasp, 4.3.2)."""

    class Params(StrictModel):
        request: Literal["R1", "R2", "R3", "R4", "R5"] = Field(description="Which planned request to execute.")
