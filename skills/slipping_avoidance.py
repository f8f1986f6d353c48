"""Grasp with slipping avoidance: f_n = k_s f_nLS + |C_d(s) ω̂|, eqs. (3.49)–(3.52)."""

from pydantic import Field

from runner.config.types import PositiveFloat, StrictModel
from runner.registry import skill


@skill("slipping_avoidance")
class SlippingAvoidance:
    """Close the fingers and hold with the static + dynamic slipping-avoidance force (3.5)."""

    class Params(StrictModel):
        k_s: PositiveFloat = Field(default=1.1, description="Static safety gain k_s on f_nLS (3.50) [-].")
        k_d: PositiveFloat = Field(default=10.0, description="Dynamic gain k_d of C_d(s) (3.51) [N s/rad].")
        p_d: PositiveFloat = Field(default=7.0, description="Pole p_d of C_d(s) [rad/s].")
        z_d: PositiveFloat = Field(default=250.0, description="Zero z_d of C_d(s) [rad/s].")
        contact_force: PositiveFloat = Field(default=0.8, description="Force at which contact is declared [N].")
        approach_force: PositiveFloat = Field(default=1.7, description="Force commanded while closing [N].")
        settle_time: PositiveFloat = Field(default=0.5, description="Hold time before the next stage [s].")
