"""Collision world of a cell: robot primitives, fixture boxes and the held object, in coal via Pinocchio.

Pairs are filtered once when the world is built, so a check is a single C++ call to
`pinocchio.computeCollisions`: no Python loop per pair; a broad phase (sweep and prune over the
shapes' bounding boxes, each inflated by its largest pair margin) hands only the pairs whose boxes
overlap to the narrow phase, so the answer is the one checking every pair gives, 3-4x sooner
on the refill cell (bench/bench_planning_peers.py). Excluded pairs: geometries on the same
or on adjacent joints (they touch at the joint by construction), pairs of static geometries,
and the held object against the fingers and pads (the fingers hold it).

A `Clearance` turns into coal's per-pair security margin: a pair counts as colliding when its
distance is below the margin, so "collision-free" means "this far from the cell".
"""

from __future__ import annotations

import re
from collections import Counter
from collections.abc import Iterable
from dataclasses import dataclass

import coal
import numpy as np
import pinocchio as pin

from runner.config.fixture import Box
from runner.config.product_box import CONTACT_ALLOWANCE
from runner.config.task import ClearanceConfig
from runner.planning.exceptions import NoHeldObjectError
from runner.robot import PIVOT_JOINT, Robot

HELD_OBJECT = "held_object"
# The held object starts on its support and ends on the shelf board; shrinking its collision box
# by this much per side lets it touch them without counting as a collision [m].
HELD_OBJECT_CLEARANCE = CONTACT_ALLOWANCE
# Pinocchio numbers the geometries of a URDF link: `<link>_<k>`.
_GEOMETRY_SUFFIX = re.compile(r"_\d+$")


@dataclass(frozen=True)
class Clearance:
    """Distance the robot links and the held object must keep from the static boxes [m].

    The collision world's own: a task's `planner.clearance` (config ClearanceConfig, the edge)
    becomes one through `from_config`, the only conversion.
    """

    robot: float = 0.0
    held_object: float = 0.0

    @classmethod
    def from_config(cls, config: ClearanceConfig) -> Clearance:
        """The clearance a task asks for on its transfer moves."""
        return cls(robot=config.robot, held_object=config.held_object)


NO_CLEARANCE = Clearance()


@dataclass(frozen=True, eq=False)
class HeldObject:
    """A grasped box-shaped product.

    T_grasp_object0: object frame (centre of the bottom face, z up) in the pivot frame at
    theta = 0, i.e. the inverse of the catalogued T_object_grasp. com: estimated CoM in the object
    frame (3,) [m]. size (3,) [m]. opening: each finger's opening from centre [m].
    """

    name: str
    size: np.ndarray
    T_grasp_object0: np.ndarray
    com: np.ndarray
    opening: float

    @property
    def com_grasp0(self) -> np.ndarray:
        """CoM in the pivot frame at theta = 0 (3,) [m]."""
        return self.T_grasp_object0[:3, :3] @ self.com + self.T_grasp_object0[:3, 3]


def _adjacent(model: pin.Model, a: int, b: int) -> bool:
    """Same joint or parent/child joints."""
    return a == b or model.parents[a] == b or model.parents[b] == a


def _finger_joint_ids(robot: Robot) -> set[int]:
    """Joint ids of the prismatic fingers."""
    return {robot.augmented.getJointId(name) for name in robot.spec.finger_joints}


def _wanted(robot: Robot, geom: pin.GeometryModel, i: int, j: int) -> bool:
    """Whether pair (i, j) can collide in a way that matters."""
    oi, oj = geom.geometryObjects[i], geom.geometryObjects[j]
    if HELD_OBJECT in (oi.name, oj.name):
        other = oj if oi.name == HELD_OBJECT else oi
        return other.parentJoint not in _finger_joint_ids(robot)
    if oi.parentJoint == 0 and oj.parentJoint == 0:
        return False
    return not _adjacent(robot.augmented, oi.parentJoint, oj.parentJoint)


def _box_object(box: Box) -> pin.GeometryObject:
    """A static coal box on the universe joint."""
    shape = coal.Box(*np.asarray(box.size, float))
    return pin.GeometryObject(box.name, 0, 0, pin.SE3(np.asarray(box.T_world_box, float)), shape)


def _held_object(robot: Robot, held: HeldObject) -> pin.GeometryObject:
    """The held box on the pivot joint, centred half its height above the object origin."""
    size = np.maximum(np.asarray(held.size, float) - 2 * HELD_OBJECT_CLEARANCE, 1e-3)
    T_object_centre = np.eye(4)
    T_object_centre[2, 3] = held.size[2] / 2
    joint = robot.augmented.getJointId(PIVOT_JOINT)
    placement = pin.SE3(held.T_grasp_object0 @ T_object_centre)
    return pin.GeometryObject(HELD_OBJECT, joint, 0, placement, coal.Box(*size))


class World:
    """Robot + obstacles (+ held object); answers `in_collision(q)` for augmented configurations."""

    def __init__(
        self,
        robot: Robot,
        boxes: Iterable[Box],
        held: HeldObject | None = None,
        clearance: Clearance = NO_CLEARANCE,
    ) -> None:
        self.robot = robot
        self.boxes = tuple(boxes)
        self.held = held
        self.clearance = clearance
        self.geom = pin.GeometryModel(robot.collision_model)
        for box in self.boxes:
            self.geom.addGeometryObject(_box_object(box))
        if held is not None:
            self.geom.addGeometryObject(_held_object(robot, held))
        self._add_pairs()
        self.data = robot.augmented.createData()
        self.geom_data = pin.GeometryData(self.geom)
        self._set_margins()
        # Sweep and prune culls the pairs whose bounding boxes (inflated by the pair's margin) are
        # apart; the pairs left get the same narrow-phase test, so the answer is the same. coal's
        # SSaP was the fastest of its managers on the refill cell (9 against 14 us for the
        # dynamic AABB tree per check); SaP and the AABB-tree array disagreed with the plain check.
        self.broad_phase = pin.BroadPhaseManager_SSaPCollisionManager(
            robot.augmented, self.geom, self.geom_data
        )

    def _add_pairs(self) -> None:
        """Register every wanted pair once."""
        n = len(self.geom.geometryObjects)
        for i in range(n):
            for j in range(i + 1, n):
                if _wanted(self.robot, self.geom, i, j):
                    self.geom.addCollisionPair(pin.CollisionPair(i, j))

    def pair_margin(self, i: int, j: int) -> float:
        """Security margin of pair (i, j) [m]: the clearance when one side is a static box.

        The held box is shrunk by HELD_OBJECT_CLEARANCE so it may touch its supports; a clearance
        is measured from the product's real faces, so the shrink is added back.
        """
        a, b = self.geom.geometryObjects[i], self.geom.geometryObjects[j]
        if (a.parentJoint == 0) == (b.parentJoint == 0):
            return 0.0
        moving = b if a.parentJoint == 0 else a
        if moving.name == HELD_OBJECT:
            held = self.clearance.held_object
            return held + HELD_OBJECT_CLEARANCE if held > 0 else 0.0
        return self.clearance.robot

    def _set_margins(self) -> None:
        """Write the clearance into coal's collision request of every pair."""
        for pair, request in zip(self.geom.collisionPairs, self.geom_data.collisionRequests):
            request.security_margin = self.pair_margin(pair.first, pair.second)

    def with_held(self, held: HeldObject | None) -> World:
        """The same cell with another (or no) held object."""
        return World(self.robot, self.boxes, held, self.clearance)

    def with_clearance(self, clearance: Clearance) -> World:
        """The same cell and held object, keeping another clearance."""
        return World(self.robot, self.boxes, self.held, clearance)

    def without(self, names: Iterable[str]) -> World:
        """The same cell without the named boxes (e.g. the product just picked up)."""
        drop = set(names)
        return World(
            self.robot, [b for b in self.boxes if b.name not in drop], self.held, self.clearance
        )

    def in_collision(self, q: np.ndarray) -> bool:
        """True if any wanted pair collides at augmented configuration q (broad phase first)."""
        return bool(
            pin.computeCollisions(self.robot.augmented, self.data, self.broad_phase, q, True)
        )

    def colliding_pairs(self, q: np.ndarray) -> list[tuple[str, str]]:
        """Names of all colliding pairs at q (diagnostics; slower than in_collision)."""
        pin.computeCollisions(self.robot.augmented, self.data, self.geom, self.geom_data, q, False)
        names = [o.name for o in self.geom.geometryObjects]
        return [
            (names[p.first], names[p.second])
            for p, r in zip(self.geom.collisionPairs, self.geom_data.collisionResults)
            if r.isCollision()
        ]

    def words(self, name: str) -> str:
        """A geometry of the world as a person names it: the fixture, stock, product or robot link."""
        if name == HELD_OBJECT and self.held is not None:
            return f"the held {self.held.name}"
        box = next((b for b in self.boxes if b.name == name), None)
        if box is not None:
            return box.words
        return f"the robot's link {_GEOMETRY_SUFFIX.sub('', name)!r}"

    def collisions(self, q: np.ndarray) -> list[str]:
        """Each colliding pair at q in words, the moving part first: "the held P_A hits the board ..."."""
        static = {b.name for b in self.boxes}
        ordered = [(b, a) if a in static else (a, b) for a, b in self.colliding_pairs(q)]
        return [f"{self.words(moving)} hits {self.words(other)}" for moving, other in ordered]

    def common_collisions(self, qs: Iterable[np.ndarray], shown: int = 3) -> list[str]:
        """The collisions most configurations share, most frequent first, with how many they block."""
        qs = list(qs)
        counts = Counter(hit for q in qs for hit in dict.fromkeys(self.collisions(q)))
        return [f"{hit} (in {n} of {len(qs)})" for hit, n in counts.most_common(shown)]

    def object_pose(self, q: np.ndarray) -> np.ndarray:
        """T_world_object (4x4) of the held object at augmented configuration q."""
        if self.held is None:
            raise NoHeldObjectError("the object pose")
        return self.robot.frame_pose(q, "pivot_frame") @ self.held.T_grasp_object0
