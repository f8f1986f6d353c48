"""Leaving the place again: the release's level retreat, checked on R5's goal configurations.

Algorithm 1's text counts a "retrait" after the place among the motion segments of a pick and
place. A place configuration the gripper cannot back out of is a dead end on the real cell: in
the shipped cell the level front grasp reaches into the narrow bottom facing but cannot be backed
out level (the same arm pose 8 cm further out is beyond the joint limits). R5's goals are
therefore accepted only when the straight retreat of `skills/release.py` is followable.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from runner.planning.exceptions import ConstrainedPathError
from runner.planning.geodesic_path import cartesian_path
from runner.planning.ik import IKSettings
from runner.robot import Robot
from runner.world import World


def retreat_direction(T_base_grasp: np.ndarray) -> np.ndarray:
    """Unit vector (3,) opposite to the approach axis x, made horizontal.

    After a gripper pivot the approach axis is tilted; backing off along it would sweep the
    hand into the board under or over the product, so the retreat stays level.
    """
    d = -T_base_grasp[:3, 0].copy()
    d[2] = 0.0
    n = float(np.linalg.norm(d))
    return d / n if n > 1e-6 else -T_base_grasp[:3, 0]


@dataclass(frozen=True, eq=False)
class RetreatCheck:
    """Whether the grasp frame can back off `distance` [m] level from a configuration, collision-free.

    world: the cell without the held object (the fingers have let go of it).
    """

    robot: Robot
    world: World
    distance: float
    ik: IKSettings = IKSettings()

    @property
    def description(self) -> str:
        """What a rejected goal lacks, for the error message."""
        return f"no level retreat of {self.distance:g} m from there (the release's back-off)"

    def __call__(self, q: np.ndarray) -> bool:
        T = self.robot.frame_pose(q, self.robot.grasp_frame)
        T_goal = T.copy()
        T_goal[:3, 3] += self.distance * retreat_direction(T)
        free = lambda x: not self.world.in_collision(x)  # noqa: E731
        try:
            cartesian_path(
                self.robot, self.robot.grasp_frame, q, T_goal, self.robot.index.arm, free, self.ik
            )
        except ConstrainedPathError:
            return False
        return True
