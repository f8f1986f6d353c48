"""What a motion-planning skill (Algorithm 1) and a backend's tools plan with: the manipulator planner over the
standard and augmented models (OMPL in joint space, IK), constrained Cartesian paths, TOPPRA
timing and the dense re-check, the segments and result it returns, and the planning errors.

Re-exports of runner.planning; a skill imports them from here.
"""

from runner.planning.exceptions import (
    GoalRejectedError,
    PathCheckError,
    PivotNotOfferedError,
    PlanningError,
)
from runner.planning.geodesic_path import cartesian_path
from runner.planning.ik import ik_solutions
from runner.planning.manipulator_planner import ManipulatorPlanner, Model, Target
from runner.planning.path_constraint import GraspPointBox, PathConstraint
from runner.planning.pivot_aware import PivotResult
from runner.planning.segment import PIVOTING, SLIPPING_AVOIDANCE, Segment, constant_segment
from runner.planning.timing import time_path
from runner.planning.trajectory_check import check_timed_path

__all__ = [
    "cartesian_path",
    "ik_solutions",
    "GoalRejectedError",
    "PathCheckError",
    "PivotNotOfferedError",
    "PlanningError",
    "ManipulatorPlanner",
    "Model",
    "Target",
    "GraspPointBox",
    "PathConstraint",
    "PivotResult",
    "PIVOTING",
    "SLIPPING_AVOIDANCE",
    "Segment",
    "constant_segment",
    "time_path",
    "check_timed_path",
]
