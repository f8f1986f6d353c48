"""Shared building blocks of the config language: strict base model, vectors, poses."""

from __future__ import annotations

import math
from typing import Annotated, Any

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

QUAT_NORM_TOLERANCE = 1e-2  # a hand-typed unit quaternion (0.7071 …) is close, not exact


class StrictModel(BaseModel):
    """Base of every config model: unknown keys are errors, no silent coercion, finite numbers."""

    model_config = ConfigDict(extra="forbid", strict=True, allow_inf_nan=False, frozen=True)


Vec3 = Annotated[list[float], Field(min_length=3, max_length=3)]
Vec4 = Annotated[list[float], Field(min_length=4, max_length=4)]
PositiveFloat = Annotated[float, Field(gt=0)]
NonNegativeFloat = Annotated[float, Field(ge=0)]
Name = Annotated[str, Field(min_length=1, pattern=r"^[A-Za-z0-9_.\-]+$")]


def rpy_to_matrix(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """Rotation R = Rz(yaw) Ry(pitch) Rx(roll), the URDF convention. Shape (3, 3)."""
    cr, sr, cp, sp, cy, sy = (
        math.cos(roll),
        math.sin(roll),
        math.cos(pitch),
        math.sin(pitch),
        math.cos(yaw),
        math.sin(yaw),
    )
    return np.array(
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    )


def quat_to_matrix(w: float, x: float, y: float, z: float) -> np.ndarray:
    """Rotation matrix of a unit quaternion given scalar-first. Shape (3, 3)."""
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


class Pose(StrictModel):
    """A rigid transform: `{xyz: [m], rpy: [rad]}` or `{xyz: [m], quat: [w, x, y, z]}`."""

    xyz: Vec3 = Field(description="Translation [m].")
    rpy: Vec3 | None = Field(default=None, description="Roll, pitch, yaw [rad], R = Rz Ry Rx.")
    quat: Vec4 | None = Field(default=None, description="Unit quaternion [w, x, y, z].")

    @model_validator(mode="after")
    def _one_rotation(self) -> Pose:
        if self.rpy is not None and self.quat is not None:
            raise ValueError("give either rpy or quat, not both")
        if self.quat is not None:
            norm = math.sqrt(sum(q * q for q in self.quat))
            if abs(norm - 1.0) > QUAT_NORM_TOLERANCE:
                raise ValueError(
                    f"quat must be a unit quaternion [w, x, y, z]; its norm is {norm:.4g}"
                )
        return self

    def rotation(self) -> np.ndarray:
        """The rotation part. Shape (3, 3)."""
        if self.quat is not None:
            q = np.asarray(self.quat) / np.linalg.norm(self.quat)
            return quat_to_matrix(*q)
        return rpy_to_matrix(*(self.rpy or (0.0, 0.0, 0.0)))

    def matrix(self) -> np.ndarray:
        """Homogeneous transform. Shape (4, 4)."""
        T = np.eye(4)
        T[:3, :3] = self.rotation()
        T[:3, 3] = self.xyz
        return T


def require_unique(names: list[str], what: str) -> None:
    """Raise ValueError naming the repeated entries when `names` has duplicates."""
    repeated = sorted({n for n in names if names.count(n) > 1})
    if repeated:
        raise ValueError(f"{what} names must be unique; repeated: {', '.join(repeated)}")


def unique_names(field: str, what: str) -> Any:
    """A field validator refusing repeated `.name`s in the list `field`."""

    def check(cls: type, items: list) -> list:
        require_unique([x.name for x in items], what)
        return items

    return field_validator(field)(classmethod(check))


IDENTITY_POSE = Pose(xyz=[0.0, 0.0, 0.0])
