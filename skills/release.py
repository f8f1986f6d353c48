"""Open the fingers and leave the product on its support."""

from pydantic import Field

from runner.config.types import PositiveFloat, StrictModel
from runner.registry import skill


@skill("release")
class Release:
    """Ramp the grasp force down, open by `opening`, retreat along the approach axis."""

    class Params(StrictModel):
        force_rate: PositiveFloat = Field(default=2.0, description="Force ramp-down rate [N/s] (FACTS: 2 N/s).")
        opening: PositiveFloat = Field(default=0.02, description="Extra opening beyond the product width [m].")
        retreat: PositiveFloat = Field(default=0.08, description="Retreat distance along −x of the grasp frame [m].")
