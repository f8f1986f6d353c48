"""Pinocchio models of the arm: standard r_s and augmented r_v with the virtual pivot joint (4.2).

r_v adds one revolute joint `pivot_joint` about the grasp z-axis (the actuation axis, which is
also the pivot axis) between the gripper and the grasped object. Its child frame `pivot_frame`
carries the held object: T_world_object = T_world_grasp · Rz(theta) · T_grasp_object0, where
T_grasp_object0 is the catalogued grasp and theta the relative gripper/object angle [rad].
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import NamedTuple

import numpy as np
import pinocchio as pin

from runner.exceptions import RobotModelError

ARM_JOINTS = tuple(f"iiwa_joint_{i}" for i in range(1, 8))
FINGER_JOINTS = ("wsg_finger_left_joint", "wsg_finger_right_joint")
GRASP_FRAME = "grasp_frame"
PIVOT_JOINT = "pivot_joint"
PIVOT_FRAME = "pivot_frame"
DEFAULT_URDF = Path(__file__).resolve().parent.parent / "cells" / "urdf" / "iiwa7_wsg50.urdf"
# KUKA publishes no joint acceleration limits; these are conservative planning values [rad/s^2].
DEFAULT_ACCELERATION = (3.0, 3.0, 3.5, 3.5, 4.0, 5.0, 5.0)
# The virtual joint can turn freely through the half-plane below the grasp point [rad].
PIVOT_LIMIT = np.pi
# Pivoting is driven by gravity at low grasp force; the planner never asks for more [rad/s].
PIVOT_SPEED = 1.0
# Angular acceleration allowed to the virtual joint when timing a pivoting segment [rad/s^2].
PIVOT_ACCELERATION = 2.0


class JointIndex(NamedTuple):
    """Positions of the arm, finger and pivot coordinates in the augmented q vector."""

    arm: np.ndarray      # (7,) int
    fingers: np.ndarray  # (2,) int
    pivot: int


class EngineGaps(NamedTuple):
    """What of the engine's joints and frames a URDF model lacks (each list empty when all is there)."""

    arm: list[str]               # ARM_JOINTS not in the model
    fingers: list[str]           # FINGER_JOINTS not in the model
    frames: list[str]            # GRASP_FRAME, when not in the model
    multi_coordinate: list[str]  # named joints with more than one coordinate (continuous, planar, ...)


def engine_gaps(model: pin.Model) -> EngineGaps:
    """The engine's joint and frame names that `model` lacks, or has as multi-coordinate joints."""
    present = [n for n in (*ARM_JOINTS, *FINGER_JOINTS) if model.existJointName(n)]
    return EngineGaps([n for n in ARM_JOINTS if n not in present],
                      [n for n in FINGER_JOINTS if n not in present],
                      [] if model.existFrame(GRASP_FRAME) else [GRASP_FRAME],
                      [n for n in present if model.joints[model.getJointId(n)].nq != 1])


def link_names(model: pin.Model) -> list[str]:
    """The model's links (body frames) in model order."""
    return [f.name for f in model.frames if f.type == pin.FrameType.BODY]


def _require_engine_names(model: pin.Model, urdf: Path) -> None:
    """Raise RobotModelError naming every joint or frame the engine needs that `model` lacks."""
    gaps = engine_gaps(model)
    if any(gaps):
        raise RobotModelError(urdf, gaps, list(model.names)[1:], link_names(model))


def _add_pivot_joint(model: pin.Model) -> pin.Model:
    """r_v from r_s: a revolute joint about grasp z placed at the grasp frame (4.2)."""
    augmented = pin.Model(model)
    grasp = augmented.frames[augmented.getFrameId(GRASP_FRAME)]
    joint_id = augmented.addJoint(grasp.parentJoint, pin.JointModelRZ(), grasp.placement,
                                  PIVOT_JOINT, np.array([10.0]), np.array([PIVOT_SPEED]),
                                  np.array([-PIVOT_LIMIT]), np.array([PIVOT_LIMIT]))
    augmented.appendBodyToJoint(joint_id, pin.Inertia.Zero(), pin.SE3.Identity())
    augmented.addFrame(pin.Frame(PIVOT_FRAME, joint_id, 0, pin.SE3.Identity(), pin.FrameType.OP_FRAME))
    return augmented


def _joint_index(model: pin.Model) -> JointIndex:
    """Index arrays into q for the named joints."""
    idx = lambda name: model.joints[model.getJointId(name)].idx_q  # noqa: E731
    return JointIndex(np.array([idx(n) for n in ARM_JOINTS]), np.array([idx(n) for n in FINGER_JOINTS]),
                      idx(PIVOT_JOINT))


@dataclass(frozen=True, eq=False)
class Robot:
    """The arm in its two kinematic models; all poses are 4x4 in the base frame `world`."""

    standard: pin.Model            # r_s: 7 arm + 2 finger coordinates
    augmented: pin.Model           # r_v: r_s + pivot_joint
    collision_model: pin.GeometryModel  # primitives of r_v (the pivot body holds none)
    index: JointIndex
    acceleration_limits: np.ndarray  # (7,) [rad/s^2]
    urdf: Path
    data: pin.Data = field(repr=False)

    @classmethod
    def load(cls, urdf: Path | str = DEFAULT_URDF,
             acceleration_limits: tuple[float, ...] = DEFAULT_ACCELERATION) -> "Robot":
        """Build r_s from the URDF and r_v from r_s; RobotModelError when it lacks the engine's names."""
        standard = pin.buildModelFromUrdf(str(urdf))
        _require_engine_names(standard, Path(urdf))
        augmented = _add_pivot_joint(standard)
        collision = pin.buildGeomFromUrdf(standard, str(urdf), pin.COLLISION)
        return cls(standard, augmented, collision, _joint_index(augmented),
                   np.asarray(acceleration_limits, float), Path(urdf), augmented.createData())

    @property
    def lower(self) -> np.ndarray:
        """Arm lower joint limits (7,) [rad]."""
        return self.augmented.lowerPositionLimit[self.index.arm]

    @property
    def upper(self) -> np.ndarray:
        """Arm upper joint limits (7,) [rad]."""
        return self.augmented.upperPositionLimit[self.index.arm]

    @property
    def velocity_limits(self) -> np.ndarray:
        """Arm joint speed limits (7,) [rad/s]."""
        return self.augmented.velocityLimit[self.index.arm]

    def full_q(self, arm: np.ndarray, pivot: float = 0.0, opening: float = 0.04) -> np.ndarray:
        """Augmented configuration from arm angles [rad], pivot [rad] and finger opening [m]."""
        q = pin.neutral(self.augmented)
        q[self.index.arm] = arm
        q[self.index.fingers] = opening
        q[self.index.pivot] = pivot
        return q

    def frame_pose(self, q: np.ndarray, frame: str) -> np.ndarray:
        """T_world_frame (4x4) at augmented configuration q."""
        frame_id = self.augmented.getFrameId(frame)
        pin.framesForwardKinematics(self.augmented, self.data, q)
        return self.data.oMf[frame_id].homogeneous.copy()

    def T_world_grasp(self, arm: np.ndarray) -> np.ndarray:
        """Grasp frame pose (4x4) for arm angles (7,) [rad]."""
        return self.frame_pose(self.full_q(arm), GRASP_FRAME)


def rot_z(angle: float) -> np.ndarray:
    """Homogeneous rotation about z by angle [rad] (4x4)."""
    c, s = np.cos(angle), np.sin(angle)
    T = np.eye(4)
    T[:2, :2] = [[c, -s], [s, c]]
    return T


def T_world_object(T_world_grasp: np.ndarray, theta: float, T_grasp_object0: np.ndarray) -> np.ndarray:
    """Object pose through the virtual joint: T_world_grasp · Rz(theta) · T_grasp_object0 (4.2)."""
    return T_world_grasp @ rot_z(theta) @ T_grasp_object0


def hanging_angle(R_world_grasp: np.ndarray, com_grasp0: np.ndarray) -> float:
    """Virtual-joint angle [rad] that puts the CoM straight below the grasp point, minimising (4.1).

    com_grasp0: CoM position (3,) [m] in the pivot frame at theta = 0 (T_grasp_object0 · com).
    The CoM can only turn in the grasp x-y plane, so the minimiser of the angle (4.1) aligns the
    in-plane CoM direction with the in-plane gravity direction.
    """
    g_grasp = R_world_grasp.T @ np.array([0.0, 0.0, -1.0])
    p, g = com_grasp0[:2], g_grasp[:2]
    if np.linalg.norm(p) < 1e-9 or np.linalg.norm(g) < 1e-9:
        return 0.0
    return float(np.arctan2(p[0] * g[1] - p[1] * g[0], p @ g))
