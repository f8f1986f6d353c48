"""The blind push of a placed product deeper into its facing (end of 4.4.1)."""

from pydantic import Field

from runner.config.types import PositiveFloat, StrictModel
from runner.registry import skill


@skill("push")
class Push:
    """Close the gripper, touch the product's front face and push it back by `distance`."""

    class Params(StrictModel):
        distance: PositiveFloat = Field(default=0.03, description="Push depth into the facing [m].")
        speed: PositiveFloat = Field(default=0.03, description="Push speed [m/s].")
