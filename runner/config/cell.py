"""A robot cell: the arm, gripper, fingertip pads, sensors and fixtures."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, ValidationInfo, field_validator, model_validator

from runner.config.cell_sim import CellSimConfig, TactileNoise
from runner.config.file_ref import FileRef
from runner.config.fixture import Fixture, Shelf
from runner.config.ros2 import Ros2Config
from runner.config.types import (
    IDENTITY_POSE,
    Name,
    NonNegativeFloat,
    Pose,
    PositiveFloat,
    StrictModel,
    unique_names,
)


class RobotConfig(StrictModel):
    """The arm and the frames the planner and executor use.

    The joints and hand links are required, not derived from the URDF: `arm_joints` fixes the order
    of `home` and of every joint vector the engine reports, which a URDF's tree does not say to
    the user writing `home`; and a URDF may hold more than the arm (a rail, a pan-tilt camera, a
    second arm), where a guess would silently drive the wrong joints. Named, each is checked
    against the URDF by `validate`, which lists the valid names.
    """

    urdf: FileRef = Field(description="URDF of arm + gripper + camera, relative to this file.")
    base: Pose = Field(
        default=IDENTITY_POSE, description="T_world_base of the robot base [m, rad]."
    )
    arm_joints: list[str] = Field(
        min_length=1,
        description="The arm's URDF joints, base to flange: the "
        "order of `home` and of every joint vector (one coordinate each).",
    )
    finger_joints: list[str] = Field(
        min_length=1,
        description="The gripper's prismatic URDF finger joints, each at half the opening.",
    )
    hand_links: list[str] = Field(
        min_length=1,
        description="URDF links of the hand (palm, fingers, "
        "pads, camera) whose collision shapes touch products in the simulator.",
    )
    pad_links: list[str] = Field(
        min_length=1,
        description="URDF links of the fingertip pads, whose "
        "rubber grips a product with its own friction.",
    )
    acceleration_limits: list[PositiveFloat] = Field(
        min_length=1, description="Acceleration limit per arm joint [rad/s^2] (URDFs carry none)."
    )
    home: list[float] = Field(
        min_length=1, description="Home joint configuration, one value per arm joint [rad]."
    )

    @field_validator("arm_joints", "finger_joints")
    @classmethod
    def _distinct_joints(cls, names: list[str], info: ValidationInfo) -> list[str]:
        """Each joint drives one coordinate: none named twice, no finger among the arm joints."""
        arm = info.data.get("arm_joints", []) if info.field_name == "finger_joints" else []
        twice = sorted({n for n in names if names.count(n) > 1 or n in arm})
        if twice:
            raise ValueError(f"{', '.join(twice)} named twice (in arm_joints or finger_joints)")
        return names

    grasp_frame: str = Field(
        default="grasp_frame", description="URDF frame between the pads; z = actuation axis."
    )
    camera_frame: str = Field(
        default="camera_optical_frame", description="URDF frame of the eye-in-hand camera."
    )


class GripperConfig(StrictModel):
    """The parallel gripper's force loop as the WSG-50 script interface runs it (appendix C)."""

    max_force: PositiveFloat = Field(
        default=10.0, description="Largest grasp force commanded, per finger [N]."
    )
    min_force: PositiveFloat = Field(
        default=1.0, description="Smallest grasp force kept while holding [N]."
    )
    command_rate: PositiveFloat = Field(default=50.0, description="Velocity command rate [Hz].")
    dead_band: NonNegativeFloat = Field(
        default=0.005, description="Velocity commands below this are clipped to 0 [m/s]."
    )
    max_width: PositiveFloat = Field(
        default=0.11, description="Largest opening between the pads [m]."
    )
    force_gain: PositiveFloat = Field(
        default=0.01,
        description="Force loop: finger velocity per force error [m/(s N)] (FACTS: 5–20 mm/s/N).",
    )

    @model_validator(mode="after")
    def _range(self) -> GripperConfig:
        if self.min_force >= self.max_force:
            raise ValueError(
                f"min_force {self.min_force} N must be below max_force {self.max_force} N"
            )
        return self


class PadConfig(StrictModel):
    """What the controller believes of the soft fingertip: radius model (2.24), pressure class k
    (2.23), LuGre stiffness (table 3.1). The simulator reads the `sim.pad:` truth instead."""

    delta: PositiveFloat = Field(
        default=0.004824, description="Radius model coefficient δ [m/N^γ] (B.1)."
    )
    gamma: PositiveFloat = Field(default=0.2545, description="Radius model exponent γ [-] (B.1).")
    k: PositiveFloat = Field(
        default=4.0, description="Pressure distribution class k [-] (2.23), appendix B.2."
    )
    sigma0: PositiveFloat = Field(
        default=50.0, description="Rotational asperity stiffness σ0 [N m/rad] (table 3.1)."
    )
    radius: PositiveFloat = Field(default=0.025, description="Hemispherical pad radius r_p [m].")


class TactileConfig(TactileNoise):
    """What the controller believes of each finger's 6-axis force/tactile sensor: its rate, noise
    and identified torque scale (the simulator reads the `sim.tactile:` truth instead)."""

    torque_scale: PositiveFloat = Field(
        default=1.0,
        description="Measured maximum friction torque over the contact model's 2 μ ξ_k ν_k δ "
        "f_n^(γ+1) [-] (B.2), as the torsional rub identifies it (skills/torsional_rub.py): the "
        "sensors' torque gain and the pad model's error in one number. The controller divides "
        "measured torques by it; 1 is uncalibrated.",
    )


class CameraConfig(StrictModel):
    """The eye-in-hand RGB-D camera (a D435i colour stream by default)."""

    width: int = Field(default=640, gt=0, description="Image width [px].")
    height: int = Field(default=480, gt=0, description="Image height [px].")
    fx: PositiveFloat = Field(default=615.0, description="Focal length x [px].")
    fy: PositiveFloat = Field(default=615.0, description="Focal length y [px].")
    cx: float = Field(default=320.0, description="Principal point x [px].")
    cy: float = Field(default=240.0, description="Principal point y [px].")
    rate: PositiveFloat = Field(default=30.0, description="Frame rate [Hz].")
    depth_noise: NonNegativeFloat = Field(
        default=0.001, description="Depth noise standard deviation [m]."
    )


class CellConfig(StrictModel):
    """A robot cell: one YAML file in cells/."""

    kind: Literal["cell"] = Field(description="Always 'cell'.")
    name: Name = Field(description="Cell name.")
    robot: RobotConfig = Field(
        description="The arm: URDF, base pose, home, the frames and joints the engine drives."
    )
    gripper: GripperConfig = Field(
        default_factory=GripperConfig, description="The parallel gripper's force loop."
    )
    pad: PadConfig = Field(
        default_factory=PadConfig, description="The soft fingertip pad's contact model."
    )
    tactile: TactileConfig = Field(
        default_factory=TactileConfig, description="The fingers' force/tactile sensors."
    )
    camera: CameraConfig = Field(
        default_factory=CameraConfig, description="The eye-in-hand RGB-D camera."
    )
    sim: CellSimConfig = Field(
        default_factory=CellSimConfig,
        description="The pads' and tactile sensors' truth: only the simulator reads this block.",
    )
    fixtures: list[Fixture] = Field(
        default_factory=list, description="Tray, shelves, desks, boxes."
    )
    backend: Name = Field(
        default="sim",
        description="Backend plugin the cell runs on (`shelfbot backends` "
        "lists them; `run --backend` overrides it).",
    )
    ros2: Ros2Config = Field(
        default_factory=Ros2Config, description="How the `ros2` backend reaches the cell."
    )

    _unique_fixtures = unique_names("fixtures", "fixture")

    def fixture(self, name: str) -> Fixture:
        """The fixture `name`; KeyError lists the valid names."""
        for f in self.fixtures:
            if f.name == name:
                return f
        raise KeyError(
            f"cell {self.name!r} has no fixture {name!r}; fixtures: {[f.name for f in self.fixtures]}"
        )

    def shelves(self) -> list[Shelf]:
        """The cell's shelves."""
        return [f for f in self.fixtures if isinstance(f, Shelf)]
