"""The cell's `sim:` block: the truth of the pads and tactile sensors, read only by the simulator.

The controller believes the cell's `pad:` and `tactile:` blocks (the thesis' identified values);
the plant is a pad and a sensor of their own, as real hardware is: a silicone pad whose radius
model and pressure class differ from the identified ones by the identification's error, whose
torsional stiffness follows from its material, two pads cut from one mould that differ a little,
and a sensor with a gain error, cross-talk, a drifting bias and noise.
"""

from __future__ import annotations

import math

from pydantic import Field

from runner.config.types import NonNegativeFloat, PositiveFloat, StrictModel, Vec3

MINDLIN_FACTOR = 16.0 / 3.0  # k_t = (16/3) G a^3, a bonded circular contact in torsion [-]


class PadMaterial(StrictModel):
    """The pad's rubber, from which its torsional stiffness follows (Mindlin).

    A circular contact of radius a on an elastic half-space of shear modulus G resists a twist
    with k_t = (16/3) G a^3 [N m/rad] (Mindlin 1949; K. L. Johnson, Contact Mechanics, 1985,
    section 7.3, eq. 7.43 with full stick). Cast silicone fingertips have G = 0.1-0.5 MPa
    (shore 00-30 ... A-20), which with a = 7 mm gives 0.2-1 N m/rad.
    """

    shear_modulus: PositiveFloat = Field(
        default=0.3e6, description="Shear modulus G of the pad rubber [Pa] (silicone 0.1-0.5 MPa)."
    )
    reference_force: PositiveFloat = Field(
        default=5.0,
        description="Normal force [N] whose contact radius a = δ f^γ (2.24) sets the Mindlin "
        "stiffness; the bristles' stiffness per area is matched to it there.",
    )


class PadTruth(StrictModel):
    """The true soft fingertip: radius model (2.24), pressure class (2.23), material, spread."""

    delta: PositiveFloat = Field(
        default=0.00498, description="True radius model coefficient δ [m/N^γ] (2.24)."
    )
    gamma: PositiveFloat = Field(
        default=0.262, description="True radius model exponent γ [-] (2.24)."
    )
    k: PositiveFloat = Field(
        default=3.6, description="True pressure distribution class k [-] (2.23)."
    )
    radius: PositiveFloat = Field(default=0.025, description="Hemispherical pad radius r_p [m].")
    material: PadMaterial = Field(
        default_factory=PadMaterial, description="The rubber the torsional stiffness follows from."
    )
    damping_time: NonNegativeFloat = Field(
        default=2e-3,
        description="Bristle damping time σ1/σ0 [s]: the rubber's loss (a loss factor of ~0.1 at "
        "the grasp's ~10 Hz torsional mode).",
    )
    finger_spread: float = Field(
        default=0.04,
        ge=0.0,
        lt=0.5,
        description="Per-finger spread s [-]: the left pad's stiffness and friction are (1 + s) "
        "and the right pad's (1 - s) times the nominal.",
    )

    def contact_radius(self, f_n: float) -> float:
        """True contact radius a = δ f_n^γ [m] at normal force f_n [N], eq. (2.24)."""
        return self.delta * f_n**self.gamma

    def torsional_stiffness(self) -> float:
        """One pad's torsional stiffness k_t = (16/3) G a^3 [N m/rad] at the reference force."""
        a = self.contact_radius(self.material.reference_force)
        return MINDLIN_FACTOR * self.material.shear_modulus * a**3

    def shear_stiffness(self) -> float:
        """Bristle stiffness per contact area κ [N/m^3]: κ π a^4 / 2 = k_t at the reference force
        (a Winkler bed matched to Mindlin there)."""
        a = self.contact_radius(self.material.reference_force)
        return self.torsional_stiffness() / (math.pi * a**4 / 2.0)


class TactileNoise(StrictModel):
    """A 6-axis fingertip sensor's rate and noise: believed (cell `tactile:`) or true (`sim:`)."""

    rate: PositiveFloat = Field(default=500.0, description="Sample rate [Hz].")
    force_noise: NonNegativeFloat = Field(
        default=0.02, description="Force noise standard deviation [N]."
    )
    torque_noise: NonNegativeFloat = Field(
        default=2e-4, description="Torque noise standard deviation [N m]."
    )
    bias_drift: NonNegativeFloat = Field(
        default=0.005, description="Bias random-walk intensity [N/sqrt(s)]."
    )


class TactileTruth(TactileNoise):
    """The true 6-axis fingertip sensor: what it reads of the load it carries.

    reading = gain (I + cross-talk) load + origin offset x force + bias + noise, per finger.
    """

    force_gain: PositiveFloat = Field(
        default=0.97, description="Force calibration gain [-] (reads 0.97 N of 1 N)."
    )
    torque_gain: PositiveFloat = Field(
        default=0.92, description="Torque calibration gain [-] (reads 0.92 N m of 1 N m)."
    )
    cross_talk: float = Field(
        default=0.01,
        ge=0.0,
        lt=0.5,
        description="Cross-talk [-]: the share of each force (torque) axis read on the other "
        "force (torque) axes.",
    )
    origin_offset: Vec3 = Field(
        default=[0.0, 0.0005, 0.0],
        description="Where the sensor's calibrated origin really sits off the pad centre, in the "
        "sensor frame [m]: the torque about it picks up offset x force.",
    )


class CellSimConfig(StrictModel):
    """The cell's truth that only the simulator reads: the pads and the tactile sensors."""

    pad: PadTruth = Field(default_factory=PadTruth, description="The pads' truth.")
    tactile: TactileTruth = Field(
        default_factory=TactileTruth, description="The tactile sensors' truth."
    )
