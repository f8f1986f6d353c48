"""The held object's true physics, as only the simulator may know it (the object's `sim:` block)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from runner.backends.sim.exceptions import SimParameterError


@dataclass(frozen=True)
class ObjectTruth:
    """True in-plane properties of the held object (the object's `sim:` block + geometry).

    mass [kg]; inertia [kg m^2] about the grasp axis through the CoM; com [m] (2,): CoM in the
    pad plane relative to the pad centre at grasp time; mu [-]; beta_A [N s/m^3];
    face_min, face_max [m] (2,): extent of the gripped face in the same frame; thickness [m]:
    extent along the grasp axis.
    """

    mass: float
    inertia: float
    com: tuple[float, float]
    mu: float
    beta_A: float
    face_min: tuple[float, float] = (-0.05, -0.05)
    face_max: tuple[float, float] = (0.05, 0.05)
    thickness: float = 0.05

    def __post_init__(self) -> None:
        for name in ("mass", "inertia", "mu", "thickness"):
            if not getattr(self, name) > 0:
                raise SimParameterError(f"object {name} must be > 0", getattr(self, name))
        if self.beta_A < 0:
            raise SimParameterError("object beta_A must be >= 0", self.beta_A)


def box_size(geometry) -> np.ndarray:
    """Full extents [m] of the product's bounding box in the object frame."""
    if geometry.type == "box":
        return np.asarray(geometry.size, dtype=float)
    return np.array([2 * geometry.radius, 2 * geometry.radius, geometry.height])


def box_corners(size: np.ndarray) -> np.ndarray:
    """The 8 corners of the box in the object frame (origin at the bottom-face centre). Shape (8, 3)."""
    signs = np.array([[sx, sy, 0.0] for sx in (-0.5, 0.5) for sy in (-0.5, 0.5)] * 2)
    signs[4:, 2] = 1.0
    return signs * size


def truth_from_config(obj, T_object_grasp: np.ndarray) -> ObjectTruth:
    """ObjectTruth of a product (runner.config.object.ObjectConfig) held in grasp T_object_grasp (4,4).

    The inertia is that of a uniform box about the true CoM (the sim block gives no inertia);
    the gripped face is the box's extent in the pad plane, so the pad leaves it at its edge.
    """
    T = np.asarray(T_object_grasp, dtype=float)
    R, t = T[:3, :3], T[:3, 3]
    size = box_size(obj.geometry)
    com_g = R.T @ (np.asarray(obj.sim.com) - t)
    corners_g = (box_corners(size) - t) @ R  # (8, 3) in the grasp frame
    m = obj.sim.mass
    inertia_obj = (
        m
        / 12.0
        * np.diag(
            [size[1] ** 2 + size[2] ** 2, size[0] ** 2 + size[2] ** 2, size[0] ** 2 + size[1] ** 2]
        )
    )
    z = R[:, 2]
    return ObjectTruth(
        mass=m,
        inertia=float(z @ inertia_obj @ z),
        com=(float(com_g[0]), float(com_g[1])),
        mu=obj.sim.mu,
        beta_A=obj.sim.beta_A,
        face_min=tuple(corners_g[:, :2].min(0).tolist()),
        face_max=tuple(corners_g[:, :2].max(0).tolist()),
        thickness=float(np.ptp(corners_g[:, 2])),
    )
