"""The pivot-aware move (Algorithm 1) as the task planner sees it: its result and its provider.

Algorithm 1 lives in a motion-planning skill (runner.api.skill.MotionPlanningSkill; the built-in
is `pivot_move`, skills/pivot_move.py). The runner never imports skills: it asks the skill
registry for the skill of that role (the only one, the built-in, or the one named) and calls its
`plan`, or is handed such a function. A bound `plan` of a module-level skill class pickles by
reference, so worker processes planning grasp candidates get it too.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal, Protocol

import numpy as np

from runner.planning.manipulator_planner import ManipulatorPlanner
from runner.planning.segment import Segment
from runner.registry import SkillRegistry


@dataclass(frozen=True)
class PivotResult:
    """Q_r (4.2) and M_r (4.3): N in {1, 2} segments; `branch` says which line of Algorithm 1
    returned ("vertical_object": the planner of 4.1 instead)."""

    segments: tuple[Segment, ...]
    branch: Literal["standard", "vertical_object_pivot", "gripper_pivot", "vertical_object"]

    @property
    def modalities(self) -> tuple[int, ...]:
        """M_r = (m_r1, ..., m_rN)."""
        return tuple(s.modality for s in self.segments)


class PivotAwarePlan(Protocol):
    """PivotingPlan(q0, T_d^b, r_s, r_v, c_t) of Algorithm 1: arm q0 (n,) [rad], pivot theta0 [rad]."""

    def __call__(
        self, planner: ManipulatorPlanner, q0: np.ndarray, theta0: float, T_world_goal: np.ndarray
    ) -> PivotResult: ...


def registered_pivot_aware(
    registry: SkillRegistry | None = None, name: str | None = None
) -> PivotAwarePlan:
    """The `plan` of the registry's motion-planning skill (`name`, else the one of that role);
    built-ins and plugins when no registry is given. The registry checked its `plan` signature."""
    info = (registry or SkillRegistry.default()).for_role("motion_planning", name)
    return info.create().plan
