"""The hand's collision shapes (palm, fingers, fingertip pads, camera) as the plant's contact geometry.

They are the URDF's own collision primitives, placed by Pinocchio's forward kinematics at the
arm's joint state and finger opening; coal answers how deep they press into a product's box.
This is the simulator's geometry, built from the URDF the arm already loads, not the planner's.
"""

from __future__ import annotations

from pathlib import Path
from typing import NamedTuple

import coal
import numpy as np
import pinocchio as pin

CONTACT_MARGIN = 0.002  # shapes this close to a box [m] still count as touching it (a push goes on)
REACH = (
    0.35  # the hand's shapes lie within this of the grasp frame [m]: farther products are skipped
)


class HandContact(NamedTuple):
    """One hand shape against a box: point p_world (3,) [m], normal (3,) from the hand into the box,
    signed distance [m] (< 0: pressing in by that much), shape name, whether it is a fingertip pad's."""

    p_world: np.ndarray
    normal: np.ndarray
    distance: float
    shape: str
    on_pad: bool = False


def bounding_radius(shape) -> float:
    """Radius [m] of the sphere around a coal Box or Cylinder's centre that holds it."""
    if isinstance(shape, coal.Box):
        return float(np.linalg.norm(shape.halfSide))
    return float(np.hypot(shape.radius, shape.halfLength))


def _is_prismatic(joint) -> bool:
    return joint.shortname().startswith(("JointModelP",))


def levers(model: pin.Model, geom: pin.GeometryModel) -> np.ndarray | None:
    """How far [m] any shape centre of `geom` moves at most per unit change of each coordinate of
    q (nq,): a prismatic joint's 1, a revolute joint's the longest chain of placements [m] from it
    to a shape centre below it (which bounds the arm that turns). None: a joint that is neither
    one-coordinate revolute nor bounded prismatic (no bound given)."""
    if model.nq != model.nv:
        return None
    reach = np.zeros(model.njoints)  # per joint: farthest shape centre below it [m]
    for obj in geom.geometryObjects:
        length, j = float(np.linalg.norm(obj.placement.translation)), obj.parentJoint
        while j > 0:
            reach[j] = max(reach[j], length)
            length += float(np.linalg.norm(model.jointPlacements[j].translation))
            if _is_prismatic(model.joints[j]):
                i = model.idx_qs[j]
                length += max(abs(model.lowerPositionLimit[i]), abs(model.upperPositionLimit[i]))
            j = model.parents[j]
    lever = np.zeros(model.nq)
    for j in range(1, model.njoints):
        joint = model.joints[j]
        if joint.nq != 1 or not joint.shortname().startswith(("JointModelR", "JointModelP")):
            return None
        lever[model.idx_qs[j]] = 1.0 if _is_prismatic(joint) else reach[j]
    return lever if np.all(np.isfinite(lever)) else None


def _transform(T: np.ndarray) -> coal.Transform3s:
    return coal.Transform3s(np.ascontiguousarray(T[:3, :3]), np.ascontiguousarray(T[:3, 3]))


def _link(model: pin.Model, obj: pin.GeometryObject) -> str:
    """The URDF link a collision shape belongs to."""
    return model.frames[obj.parentFrame].name


class HandGeometry:
    """Collision primitives of the hand links of an Arm's URDF (runner.backends.sim.arm.Arm):
    `hand_links` and, of them, the fingertip pads `pad_links` (runner.api.RobotSpec)."""

    def __init__(
        self, model: pin.Model, urdf: Path, hand_links: tuple[str, ...], pad_links: tuple[str, ...]
    ) -> None:
        self.model = model
        full = pin.buildGeomFromUrdf(model, str(urdf), pin.COLLISION)
        self.geom = pin.GeometryModel()
        for obj in full.geometryObjects:
            if _link(model, obj) in hand_links:
                self.geom.addGeometryObject(obj)
        self.links = {o.name: _link(model, o) for o in self.geom.geometryObjects}  # shape -> link
        self.pads = frozenset(
            o.name for o in self.geom.geometryObjects if _link(model, o) in pad_links
        )
        self.data = model.createData()
        self.geom_data = pin.GeometryData(self.geom)
        self.radii = np.array([bounding_radius(o.geometry) for o in self.geom.geometryObjects])
        self.levers = levers(model, self.geom)  # [m per rad or m per m] (nq,) or None
        self._request = coal.CollisionRequest()
        self._request.enable_contact = True
        self._request.security_margin = CONTACT_MARGIN

    def place(
        self, q_full: np.ndarray, T_world_base: np.ndarray
    ) -> list[tuple[str, object, np.ndarray]]:
        """(name, coal shape, T_world_shape (4, 4)) of every hand shape at the full configuration q_full."""
        poses = self.poses(q_full, T_world_base)
        return [(obj.name, obj.geometry, T) for obj, T in zip(self.geom.geometryObjects, poses)]

    def poses(self, q_full: np.ndarray, T_world_base: np.ndarray) -> np.ndarray:
        """T_world_shape (S, 4, 4) of every hand shape at q_full, in place()'s order.

        One stacked product: the same numbers as one 4x4 product per shape, at a scene tick's rate;
        the placements copied out with tolist() (iterating Pinocchio's vector costs 3x as much).
        """
        pin.updateGeometryPlacements(self.model, self.data, self.geom, self.geom_data, q_full)
        placements = self.geom_data.oMg.tolist()
        return T_world_base @ np.array([placement.homogeneous for placement in placements])

    def T_world_frame(self, frame_id: int, T_world_base: np.ndarray) -> np.ndarray:
        """Pose (4, 4) of URDF frame `frame_id` at the configuration the last poses() or place()
        was given: the same numbers as the arm's own forward kinematics there (Arm.T_world_frame),
        without a second pass over the joints."""
        return T_world_base @ pin.updateFramePlacement(self.model, self.data, frame_id).homogeneous

    def frame_at(self, q_full: np.ndarray, frame_id: int, T_world_base: np.ndarray) -> np.ndarray:
        """Pose (4, 4) of URDF frame `frame_id` at q_full: the numbers T_world_frame gives after
        poses(q_full) (the same joint placements), without placing the shapes."""
        pin.forwardKinematics(self.model, self.data, q_full)
        return self.T_world_frame(frame_id, T_world_base)

    def contacts(
        self, shapes: list, size: np.ndarray, T_world_box: np.ndarray
    ) -> list[HandContact]:
        """Contacts of the placed hand `shapes` (from place()) with a box of full extents `size` [m]
        centred at T_world_box (4, 4)."""
        box, tf_box = coal.Box(*np.asarray(size, float)), _transform(T_world_box)
        centres = np.array([T[:3, 3] for _, _, T in shapes])  # (S, 3)
        reach = self.radii + float(np.linalg.norm(size)) / 2.0 + CONTACT_MARGIN
        found = []
        for k in np.flatnonzero(np.linalg.norm(centres - T_world_box[:3, 3], axis=1) <= reach):
            name, shape, T = shapes[k]
            result = coal.CollisionResult()
            if coal.collide(shape, _transform(T), box, tf_box, self._request, result):
                c = result.getContact(0)
                found.append(
                    HandContact(
                        np.array(c.pos),
                        np.array(c.normal),
                        float(c.penetration_depth),
                        name,
                        name in self.pads,
                    )
                )
        return found
