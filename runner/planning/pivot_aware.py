"""The pivot-aware move (Algorithm 1) as the task planner sees it: its result and its provider.

Algorithm 1 lives in the `pivot_move` skill (DESIGN.md: skills/pivot_move.py). The runner never
imports skills: it asks the skill registry for the skill and calls its `plan`, or is handed such
a function. A bound `plan` of a module-level skill class pickles by reference, so worker
processes planning grasp candidates get it too.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal, Protocol

import numpy as np

from runner.planning.exceptions import NotPivotAwareError
from runner.planning.manipulator_planner import ManipulatorPlanner
from runner.planning.segment import Segment
from runner.registry import SkillRegistry

# The skill whose `plan` is Algorithm 1 for requests R4 and R5 of the chain (4.5).
PIVOT_AWARE_SKILL = "pivot_move"


@dataclass(frozen=True)
class PivotResult:
    """Q_r (4.2) and M_r (4.3): N in {1, 2} segments; `branch` says which line of Algorithm 1 returned."""

    segments: tuple[Segment, ...]
    branch: Literal["standard", "vertical_object_pivot", "gripper_pivot"]

    @property
    def modalities(self) -> tuple[int, ...]:
        """M_r = (m_r1, ..., m_rN)."""
        return tuple(s.modality for s in self.segments)


class PivotAwarePlan(Protocol):
    """PivotingPlan(q0, T_d^b, r_s, r_v, c_t) of Algorithm 1: arm q0 (n,) [rad], pivot theta0 [rad]."""

    def __call__(self, planner: ManipulatorPlanner, q0: np.ndarray, theta0: float,
                 T_world_goal: np.ndarray) -> PivotResult: ...


def registered_pivot_aware(registry: SkillRegistry | None = None) -> PivotAwarePlan:
    """The `plan` of the registered pivot-aware skill (built-ins and plugins when no registry is given)."""
    info = (registry or SkillRegistry.default()).get(PIVOT_AWARE_SKILL)
    plan = getattr(info.cls(), "plan", None)
    if not callable(plan):
        raise NotPivotAwareError(PIVOT_AWARE_SKILL, info.origin)
    return plan
