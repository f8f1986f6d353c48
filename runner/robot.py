"""Pinocchio models of the arm: standard r_s and augmented r_v with the virtual pivot joint (4.2).

r_v adds one revolute joint `pivot_joint` about the grasp z-axis (the actuation axis, which is
also the pivot axis) between the gripper and the grasped object. Its child frame `pivot_frame`
carries the held object: T_world_object = T_world_grasp · Rz(theta) · T_grasp_object0, where
T_grasp_object0 is the catalogued grasp and theta the relative gripper/object angle [rad].
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, NamedTuple

import numpy as np
import pinocchio as pin

from runner.api.robot_spec import RobotSpec, joint_positions
from runner.exceptions import RobotModelError

if TYPE_CHECKING:  # a type only: the config package imports this module for validation
    from runner.config.cell import CellConfig

PIVOT_JOINT = "pivot_joint"
PIVOT_FRAME = "pivot_frame"
# The virtual joint can turn freely through the half-plane below the grasp point [rad].
PIVOT_LIMIT = np.pi
# Pivoting is driven by gravity at low grasp force; the planner never asks for more [rad/s].
PIVOT_SPEED = 1.0
# Angular acceleration allowed to the virtual joint when timing a pivoting segment [rad/s^2].
PIVOT_ACCELERATION = 2.0


class JointIndex(NamedTuple):
    """Positions of the arm, finger and pivot coordinates in the augmented q vector."""

    arm: np.ndarray  # (n,) int, n arm joints in RobotSpec.arm_joints order
    fingers: np.ndarray  # (f,) int
    pivot: int


class EngineGaps(NamedTuple):
    """What of the spec's joints and frames a URDF model lacks (each list empty when all is there)."""

    arm: list[str]  # spec arm joints not in the model
    fingers: list[str]  # spec finger joints not in the model
    frames: list[str]  # the spec's grasp and camera frames not in the model
    multi_coordinate: list[
        str
    ]  # named joints with more than one coordinate (continuous, planar, ...)


def engine_gaps(model: pin.Model, spec: RobotSpec) -> EngineGaps:
    """The spec's joint and frame names that `model` lacks, or has as multi-coordinate joints."""
    present = [n for n in (*spec.arm_joints, *spec.finger_joints) if model.existJointName(n)]
    frames = (spec.grasp_frame, spec.camera_frame)
    return EngineGaps(
        [n for n in spec.arm_joints if n not in present],
        [n for n in spec.finger_joints if n not in present],
        [f for f in frames if not model.existFrame(f)],
        [n for n in present if model.joints[model.getJointId(n)].nq != 1],
    )


def link_names(model: pin.Model) -> list[str]:
    """The model's links (body frames) in model order."""
    return [f.name for f in model.frames if f.type == pin.FrameType.BODY]


def _require_engine_names(model: pin.Model, spec: RobotSpec) -> None:
    """Raise RobotModelError naming every joint or frame of the spec that `model` lacks."""
    gaps = engine_gaps(model, spec)
    if any(gaps):
        raise RobotModelError(spec.urdf, gaps, list(model.names)[1:], link_names(model))


def _add_pivot_joint(model: pin.Model, grasp_frame: str) -> pin.Model:
    """r_v from r_s: a revolute joint about grasp z placed at the grasp frame (4.2)."""
    augmented = pin.Model(model)
    grasp = augmented.frames[augmented.getFrameId(grasp_frame)]
    joint_id = augmented.addJoint(
        grasp.parentJoint,
        pin.JointModelRZ(),
        grasp.placement,
        PIVOT_JOINT,
        np.array([10.0]),
        np.array([PIVOT_SPEED]),
        np.array([-PIVOT_LIMIT]),
        np.array([PIVOT_LIMIT]),
    )
    augmented.appendBodyToJoint(joint_id, pin.Inertia.Zero(), pin.SE3.Identity())
    augmented.addFrame(
        pin.Frame(PIVOT_FRAME, joint_id, 0, pin.SE3.Identity(), pin.FrameType.OP_FRAME)
    )
    return augmented


def _joint_index(model: pin.Model, spec: RobotSpec) -> JointIndex:
    """Index arrays into q for the spec's joints and the pivot."""
    return JointIndex(
        joint_positions(model, spec.arm_joints),
        joint_positions(model, spec.finger_joints),
        int(joint_positions(model, (PIVOT_JOINT,))[0]),
    )


@dataclass(frozen=True, eq=False)
class Robot:
    """The arm in its two kinematic models; all poses are 4x4 in the base frame `world`."""

    standard: pin.Model  # r_s: the URDF's arm and finger coordinates
    augmented: pin.Model  # r_v: r_s + pivot_joint
    collision_model: pin.GeometryModel  # primitives of r_v (the pivot body holds none)
    index: JointIndex
    acceleration_limits: np.ndarray  # (n,) [rad/s^2]
    spec: RobotSpec
    data: pin.Data = field(repr=False)
    # Bounds computed once from the model (runner.planning.reach), by name.
    reaches: dict = field(default_factory=dict, repr=False)

    @classmethod
    def load(cls, spec: RobotSpec) -> Robot:
        """r_s from the spec's URDF, r_v from r_s; RobotModelError when it lacks the spec's names."""
        urdf = str(spec.urdf)
        standard = pin.buildModelFromUrdf(urdf)
        _require_engine_names(standard, spec)
        augmented = _add_pivot_joint(standard, spec.grasp_frame)
        collision = pin.buildGeomFromUrdf(standard, urdf, pin.COLLISION)
        return cls(
            standard,
            augmented,
            collision,
            _joint_index(augmented, spec),
            np.asarray(spec.acceleration_limits, float),
            spec,
            augmented.createData(),
        )

    @classmethod
    def from_cell(cls, cell: CellConfig) -> Robot:
        """The robot of a cell (runner.config.cell.CellConfig): `load` of its RobotSpec."""
        return cls.load(RobotSpec.from_cell(cell))

    @property
    def urdf(self) -> Path:
        """The URDF both models were built from."""
        return self.spec.urdf

    @property
    def grasp_frame(self) -> str:
        """The frame the planner moves: the cell's grasp frame."""
        return self.spec.grasp_frame

    @property
    def n_arm(self) -> int:
        """Number of arm joints n."""
        return self.spec.n_arm

    @property
    def lower(self) -> np.ndarray:
        """Arm lower joint limits (n,) [rad]."""
        return self.augmented.lowerPositionLimit[self.index.arm]

    @property
    def upper(self) -> np.ndarray:
        """Arm upper joint limits (n,) [rad]."""
        return self.augmented.upperPositionLimit[self.index.arm]

    @property
    def velocity_limits(self) -> np.ndarray:
        """Arm joint speed limits (n,) [rad/s]."""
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
        """Grasp frame pose (4x4) for arm angles (n,) [rad]."""
        return self.frame_pose(self.full_q(arm), self.grasp_frame)


def rot_z(angle: float) -> np.ndarray:
    """Homogeneous rotation about z by angle [rad] (4x4)."""
    c, s = np.cos(angle), np.sin(angle)
    T = np.eye(4)
    T[:2, :2] = [[c, -s], [s, c]]
    return T


def T_world_object(
    T_world_grasp: np.ndarray, theta: float, T_grasp_object0: np.ndarray
) -> np.ndarray:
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
