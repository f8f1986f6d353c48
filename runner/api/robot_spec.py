"""The robot as the cell describes it: which joints are the arm and the fingers, which frames and
links the engine uses, the pad and the acceleration limits. Every joint vector the engine passes
(home, set-points, plans) has one entry per arm joint, in `arm_joints` order.

Built from the validated cell config only (no Pinocchio here): validation stays light, and nothing in
the engine, the skills or a backend names a joint or link of one particular arm.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

if (
    TYPE_CHECKING
):  # a type only: importing the config package would load the validation's URDF check
    from runner.config.cell import CellConfig


@dataclass(frozen=True)
class RobotSpec:
    """Names and limits of the cell's arm and hand; frames are URDF frames, limits per arm joint."""

    urdf: Path
    arm_joints: tuple[str, ...]  # base to flange, the order of every joint vector
    finger_joints: tuple[str, ...]  # prismatic, each at half the opening
    grasp_frame: str  # between the pads; z = actuation (and pivot) axis
    camera_frame: str  # the eye-in-hand camera's optical frame
    hand_links: tuple[str, ...]  # palm, fingers, pads, camera: what touches products
    pad_links: tuple[str, ...]  # the fingertip pads' links (their rubber grips)
    pad_radius: float  # hemispherical pad radius r_p [m]
    acceleration_limits: tuple[float, ...]  # per arm joint [rad/s^2]

    @classmethod
    def from_cell(cls, cell: CellConfig) -> RobotSpec:
        """The spec of `cell`'s robot block and pad."""
        robot = cell.robot
        return cls(
            Path(robot.urdf),
            tuple(robot.arm_joints),
            tuple(robot.finger_joints),
            robot.grasp_frame,
            robot.camera_frame,
            tuple(robot.hand_links),
            tuple(robot.pad_links),
            float(cell.pad.radius),
            tuple(float(a) for a in robot.acceleration_limits),
        )

    @property
    def n_arm(self) -> int:
        """Number of arm joints (the length of every arm joint vector)."""
        return len(self.arm_joints)


def joint_positions(model: Any, names: tuple[str, ...]) -> np.ndarray:  # model: pinocchio.Model
    """Indices into q (nq,) of the one-coordinate joints `names` of a pinocchio.Model, in that order
    (int array); the model is passed in, so this module needs no Pinocchio."""
    return np.array([model.joints[model.getJointId(n)].idx_q for n in names], dtype=int)
