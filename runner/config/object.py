"""A product: geometry, what the controller believes about friction, grasps, simulator truth."""

from __future__ import annotations

from typing import Annotated, Literal

import numpy as np
from pydantic import Field, ValidationInfo, field_validator, model_validator

from runner.config.file_ref import FileRef, ImageRef
from runner.config.types import (
    Name,
    NonNegativeFloat,
    Pose,
    PositiveFloat,
    StrictModel,
    Vec3,
    unique_names,
)

FACES = ("front", "back", "left", "right", "top", "bottom")
Face = Literal["front", "back", "left", "right", "top", "bottom"]


def _positive(vec: list[float], what: str) -> None:
    if any(v <= 0 for v in vec):
        raise ValueError(f"{what} must be > 0 in every component, got {vec}")


class BoxGeometry(StrictModel):
    """A box; the object frame sits at the centre of its bottom face, x out of the front face."""

    type: Literal["box"] = Field(default="box", description="Shape tag: 'box'.")
    size: Vec3 = Field(
        description="Extent along the object's x (depth), y (width), z (height) [m]."
    )

    @model_validator(mode="after")
    def _sizes(self) -> BoxGeometry:
        _positive(self.size, "size")
        return self

    def contains(self, p_object: list[float], margin: float = 0.0) -> bool:
        """True when a point in the object frame [m] lies inside the box grown by `margin` [m]."""
        half = np.array(self.size) / 2 + margin
        p = np.asarray(p_object) - np.array([0.0, 0.0, self.size[2] / 2])
        return bool(np.all(np.abs(p) <= half))


class CylinderGeometry(StrictModel):
    """An upright cylinder (cans, bottles); the frame sits at the centre of its bottom face."""

    type: Literal["cylinder"] = Field(default="cylinder", description="Shape tag: 'cylinder'.")
    radius: PositiveFloat = Field(description="Radius [m].")
    height: PositiveFloat = Field(description="Height along z [m].")

    def contains(self, p_object: list[float], margin: float = 0.0) -> bool:
        """True when a point in the object frame [m] lies inside the cylinder grown by `margin` [m]."""
        x, y, z = p_object
        return bool(np.hypot(x, y) <= self.radius + margin and -margin <= z <= self.height + margin)


Geometry = Annotated[BoxGeometry | CylinderGeometry, Field(discriminator="type")]


class PreGrasp(StrictModel):
    """Where the eye-in-hand camera looks at the product before the approach (4.3)."""

    pose: Pose = Field(
        description="T_object_pregrasp: grasp frame at the pre-grasp, in the object frame."
    )
    image: ImageRef = Field(
        description="Reference RGB image taken at this pose (visual servo target s*)."
    )
    depth: ImageRef | None = Field(
        default=None,
        description="Reference depth at this pose, 16-bit PNG "
        "[0.1 mm] (lifts s* to 3D); default: the image's `<stem>.depth.png`.",
    )


class Grasp(StrictModel):
    """One grasp candidate T_object_grasp with its pre-grasp (4.3)."""

    name: Name = Field(description="Unique within the product.")
    pose: Pose = Field(
        description="T_object_grasp: grasp frame (z = actuation axis) in the object frame."
    )
    pregrasp: PreGrasp = Field(
        description="The pre-grasp of this grasp: its pose and reference view (4.4)."
    )


class SimTruth(StrictModel):
    """What only the simulator may read: the product's true physics."""

    mass: PositiveFloat = Field(description="Mass [kg].")
    com: Vec3 = Field(description="True centre of mass in the object frame [m].")
    mu: PositiveFloat = Field(description="True friction coefficient pad/product [-].")
    beta_A: NonNegativeFloat = Field(
        description="True viscous friction coefficient per area [N s/m^3]."
    )
    textures: dict[Face, FileRef] = Field(
        default_factory=dict, description="Image per face (front, back, left, right, top, bottom)."
    )


class ObjectConfig(StrictModel):
    """A product of the library: one YAML file in objects/."""

    kind: Literal["object"] = Field(description="Always 'object'.")
    name: Name = Field(description="Product name jobs refer to; unique in the library.")
    description: str = Field(default="", description="Free text for people.")
    geometry: Geometry = Field(
        description="Shape and size (`type`: box or cylinder) in the object frame [m]."
    )
    mu: PositiveFloat = Field(
        description="Friction coefficient the controller believes (table 4.6) [-]."
    )
    beta_A: NonNegativeFloat = Field(
        description="Viscous coefficient the controller believes (2.64) [N s/m^3]."
    )
    com: Vec3 = Field(
        description="Estimated centre of mass in the object frame [m]; the planner uses it."
    )
    mass: PositiveFloat = Field(
        description="Estimated mass [kg]; `validate` checks the grip can carry it "
        "(k_s m g <= 2 mu max_force)."
    )
    grasps: list[Grasp] = Field(min_length=1, description="Grasp candidates, tried in order (4.5).")
    sim: SimTruth = Field(
        description="The true physics: read by the simulator only, never the controller."
    )

    _unique_grasps = unique_names("grasps", "grasp")

    @field_validator("com")
    @classmethod
    def _com_inside(cls, com: list[float], info: ValidationInfo) -> list[float]:
        geometry = info.data.get("geometry")
        if geometry is not None and not geometry.contains(com):
            raise ValueError(f"{com} lies outside the product geometry")
        return com

    @model_validator(mode="after")
    def _true_com_inside(self) -> ObjectConfig:
        if not self.geometry.contains(self.sim.com):
            raise ValueError(f"sim.com {self.sim.com} lies outside the product geometry")
        return self

    def grasp(self, name: str) -> Grasp:
        """The grasp `name`; KeyError lists the valid names."""
        for g in self.grasps:
            if g.name == name:
                return g
        raise KeyError(
            f"product {self.name!r} has no grasp {name!r}; grasps: {[g.name for g in self.grasps]}"
        )
