"""R4 of the chain (4.5): the move to the pre-place in front of the facing, and where a swing goes.

Decision on a thesis ambiguity. Section 4.3 plans R4 and R5 with the full pivoting planner, but
in 4.4 every R4 is a fixed-grasp motion (m_41 = 0) and the vertical object pivot of exp. 3 happens
at the pre-place, in R5 (line 13 of Algorithm 1: the object is held horizontally in front of the
shelf, then swings upright with the arm still). Planned through Algorithm 1, R4 swings the object
at the lift pose instead, over the pick tray, whenever the pre-place with the place's orientation
is out of reach of the lift's relative angle. So R4 goes through Algorithm 1, and when Algorithm 1
answers with a vertical object pivot, the swing is deferred to R5: R4 becomes a fixed-grasp move
to the gripper pose that holds the object at its pre-place pose with a relative angle the
augmented model r_v finds feasible there (Algorithm 1 line 17's q_v); the object arrives rotated
about the grasp axis and R5 (Algorithm 1 to the place) makes the turn in front of the facing.

A gripper pivot stays in R4 when Algorithm 1 needs it there. In the shipped cell a level front
grasp of the upright P_A cannot reach the bottom layer's pre-place at all (beyond the joint limits),
so the turn must be made before R4 ends; with R4 a fixed grasp, R5 would have to swing the tilted
P_A upright (a 0.41 rad vertical object pivot with a 3.5 cm lever), which the simulated fingers do
not let happen (pivot_not_happened). Exp. 1 of 4.4 therefore runs in its own cell
(examples/tasks/pick_and_place/cells/action_cube_exp1.yaml), where R4 is level and R5 pivots the
gripper, as in the thesis.
"""

from __future__ import annotations

import numpy as np

from runner.planning.exceptions import PlanningError
from runner.planning.manipulator_planner import ManipulatorPlanner, Model, Target
from runner.planning.segment import Segment

# Feasible relative angles at the pre-place tried for the fixed-grasp R4, smallest turn first.
PREPLACE_CANDIDATES = 4


def preplace_pose(T_world_place: np.ndarray, offset: float, rise: float) -> np.ndarray:
    """Object pre-place T_world_object (4x4): `offset` [m] out of the facing along the place's x, `rise` [m] up.

    The thesis backs off along the grasp frame's -z and -y; with the object's x out of the
    facing front, "out along x and up" is the same move for a level grasp.
    """
    T = np.array(T_world_place, float)
    T[:3, 3] += offset * T[:3, 0] + np.array([0.0, 0.0, rise])
    return T


def fixed_grasp_preplace(
    planner: ManipulatorPlanner, q_tilde: np.ndarray, T_world_preplace: np.ndarray, kind: str = "R4"
) -> Segment:
    """R4 keeping the grasp of the lift (m_41 = 0) from augmented q_tilde; raises the last PlanningError.

    The pre-place object pose itself when the current relative angle reaches it, else the gripper
    pose of a feasible relative angle there (smallest turn first).
    """
    try:
        return planner.plan(
            q_tilde, T_world_preplace, Target.OBJECT, Model.STANDARD, kind=kind
        ).segment
    except PlanningError as error:
        last = error
    for T_world_grip in feasible_grips(planner, q_tilde, T_world_preplace)[:PREPLACE_CANDIDATES]:
        try:
            return planner.plan(
                q_tilde, T_world_grip, Target.GRIPPER, Model.STANDARD, kind=kind
            ).segment
        except PlanningError as error:
            last = error
    raise last


def feasible_grips(
    planner: ManipulatorPlanner, q_tilde: np.ndarray, T_world_object: np.ndarray
) -> list[np.ndarray]:
    """Gripper poses (4x4) holding the object at T_world_object with an r_v-feasible relative angle, smallest turn first."""
    if planner.world.held is None:
        return []
    goals = planner.goals(
        q_tilde, T_world_object, Target.OBJECT, planner.active(Model.AUGMENTED), ()
    )
    pivot = planner.robot.index.pivot
    goals.sort(key=lambda q: abs(q[pivot] - q_tilde[pivot]))
    return [planner.robot.frame_pose(q, planner.robot.grasp_frame) for q in goals]
