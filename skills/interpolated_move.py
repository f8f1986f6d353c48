"""Cartesian interpolation of the grasp frame (approach (4.8) and lift, 4.3.2)."""

from typing import Literal

from pydantic import Field

from runner.config.types import PositiveFloat, StrictModel
from runner.registry import skill


@skill("interpolated_move")
class InterpolatedMove:
    """Move the grasp frame linearly in translation and by slerp in rotation to a target."""

    class Params(StrictModel):
        target: Literal["grasp", "lift"] = Field(description="grasp: T_g (4.8) from the servoed pre-grasp; "
                                                             "lift: T_l straight up.")
        speed: PositiveFloat = Field(default=0.05, description="Translational speed [m/s].")
        angular_speed: PositiveFloat = Field(default=0.5, description="Rotational speed [rad/s].")
