"""Joint margin of a grasp over the expected spread of the product's true pose (issue 12).

The visual servo finds where the product really stands, up to ±xy [m] and ±yaw [rad] off its
rough pick pose, and the approach (pre-grasp → grasp) and the lift are then interpolated from
there. A plan whose arm configuration sits near a joint limit at the rough pose can be pushed
over it by that correction. `SpreadCheck` follows both moves at each corner of the spread from a
planned pre-grasp configuration with plain DLS, as the execution's interpolated moves do
(runner.execution.timed_cartesian_move), and measures the smallest distance of any joint to its
limits on the way. With the IK's limit task instead, the check followed moves the execution does
not make: it gave P_A's right-bottom grasp 0.057 rad of margin at +5° of yaw where the stage moves
reach joint 5's limit from 4.98° on.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from runner.planning.exceptions import ConstrainedPathError
from runner.planning.geodesic_path import cartesian_path
from runner.planning.ik import IKSettings, joint_margin, solve_ik
from runner.robot import Robot, rot_z

UNREACHED = -1.0  # the margin reported when a move of the spread cannot be followed [rad]
# Arm configurations closer than this are measured as one [rad]: a timed request ends a rounding
# error (~1e-16 rad) off the goal configuration the goal check measured.
SAME_CONFIGURATION = 1e-12


class SpreadMargin(NamedTuple):
    """Smallest joint-limit margin over the spread [rad] (UNREACHED: a move failed), the joint's
    name, the corner T_rough_true (4, 4) where it occurred, and the margin asked for [rad]."""

    margin: float
    joint: str
    corner: np.ndarray
    required: float = 0.0

    @property
    def holds(self) -> bool:
        """Whether the margin asked for is kept at every corner."""
        return self.margin >= self.required

    def to_dict(self) -> dict:
        """JSON-ready."""
        offset = self.corner[:3, 3]
        yaw = float(np.arctan2(self.corner[1, 0], self.corner[0, 0]))
        return {
            "margin": self.margin,
            "joint": self.joint,
            "reached": self.margin > UNREACHED,
            "required": self.required,
            "holds": self.holds,
            "corner": {"xy": [float(offset[0]), float(offset[1])], "yaw": yaw},
        }


def spread_corners(xy: float, yaw: float) -> list[np.ndarray]:
    """T_rough_true (4, 4) at the 8 corners (±xy, ±xy, ±yaw); the rough pose itself when both are 0."""
    if xy == 0.0 and yaw == 0.0:
        return [np.eye(4)]
    corners = []
    for dx, dy, dyaw in itertools.product((-xy, xy), (-xy, xy), (-yaw, yaw)):
        T = rot_z(dyaw)
        T[:2, 3] = dx, dy
        corners.append(T)
    return corners


@dataclass(frozen=True, eq=False)
class SpreadCheck:
    """The approach and lift of one grasp at every corner of the spread, from a pre-grasp configuration.

    T_base_object: the rough pick pose; T_object_pregrasp, T_object_grasp: the grasp's poses in the
    object frame; lift: the lift height [m]; required: the joint margin a goal must keep [rad].
    """

    robot: Robot
    T_base_object: np.ndarray
    T_object_pregrasp: np.ndarray
    T_object_grasp: np.ndarray
    lift: float
    corners: tuple[np.ndarray, ...]
    required: float
    ik: IKSettings = IKSettings()
    # Corner margins by corner index, with the arm configuration measured: the goal check of R1
    # and the margin of the chosen pre-grasp measure the same configuration (the grasp frame moves
    # with the arm only).
    measured: dict[int, list[tuple[np.ndarray, SpreadMargin]]] = field(
        default_factory=dict, repr=False
    )

    @property
    def description(self) -> str:
        """What a rejected goal lacks, for the error message."""
        return (
            f"approach and lift at every corner of the pose spread with {self.required:g} rad "
            "of joint margin"
        )

    def __call__(self, q: np.ndarray) -> bool:
        # The first corner short of the margin decides (the smallest margin would be no larger).
        return all(self.measure(q, i).margin >= self.required for i in range(len(self.corners)))

    def margin(self, q_pregrasp: np.ndarray) -> SpreadMargin:
        """The smallest margin over all corners, from the pre-grasp configuration (augmented q)."""
        worst = None
        for index in range(len(self.corners)):
            m = self.measure(q_pregrasp, index)
            if worst is None or m.margin < worst.margin:
                worst = m
            if worst.margin <= UNREACHED:
                break
        return worst._replace(required=self.required)

    def measure(self, q_pregrasp: np.ndarray, index: int) -> SpreadMargin:
        """corner_margin at corner `index`, measured once per arm configuration (SAME_CONFIGURATION)."""
        arm = q_pregrasp[self.robot.index.arm]
        seen = self.measured.setdefault(index, [])
        for q, margin in seen:
            if np.max(np.abs(q - arm)) <= SAME_CONFIGURATION:
                return margin
        margin = self.corner_margin(q_pregrasp, self.corners[index])
        seen.append((arm.copy(), margin))
        return margin

    def corner_margin(self, q_pregrasp: np.ndarray, corner: np.ndarray) -> SpreadMargin:
        """Margin of the servo's pre-grasp, the approach and the lift with the product at one corner."""
        robot, arm, frame = self.robot, self.robot.index.arm, self.robot.grasp_frame
        T_object = self.T_base_object @ corner
        q = solve_ik(robot, frame, T_object @ self.T_object_pregrasp, q_pregrasp, arm, self.ik)
        if q is None:
            return SpreadMargin(UNREACHED, "pre-grasp", corner)
        T_grasp = T_object @ self.T_object_grasp
        T_lift = T_grasp.copy()
        T_lift[2, 3] += self.lift
        try:
            approach = cartesian_path(robot, frame, q, T_grasp, arm, lambda _: True, self.ik)
            lift = cartesian_path(robot, frame, approach[-1], T_lift, arm, lambda _: True, self.ik)
        except ConstrainedPathError:
            return SpreadMargin(UNREACHED, "path", corner)
        return self._worst(np.vstack([approach, lift])[:, arm], corner)

    def _worst(self, path: np.ndarray, corner: np.ndarray) -> SpreadMargin:
        """The smallest margin along an arm path (m, n)."""
        margins = [joint_margin(q, self.robot.lower, self.robot.upper) for q in path]
        m = min(margins, key=lambda x: x.margin)
        return SpreadMargin(m.margin, self.robot.spec.arm_joints[m.joint], corner)
