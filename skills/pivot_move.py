"""The pivot-aware move: Algorithm 1 (`PivotingPlan`, section 4.2) and the skill that runs it."""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import replace

import numpy as np

from runner.api import MotionPlanningSkill, skill
from runner.api.planning import (
    PIVOTING,
    SLIPPING_AVOIDANCE,
    GoalRejectedError,
    GraspPointBox,
    ManipulatorPlanner,
    Model,
    PathCheckError,
    PathConstraint,
    PivotNotOfferedError,
    PivotResult,
    PlanningError,
    Segment,
    Target,
    cartesian_path,
    check_timed_path,
    constant_segment,
    time_path,
)
from runner.api.robot_model import PIVOT_ACCELERATION, PIVOT_SPEED, hanging_angle, rot_z
from skills.catalog import PivotMoveParams

# FACTS: the author's planner skipped the vertical pivot under 0.05 rad.
VERTICAL_PIVOT_THRESHOLD = 0.05
# Pivoting needs a gravity torque about the grasp axis: CoM at least this far from it [m].
MIN_COM_DISTANCE = 0.01
# Feasible relative angles tried for the gripper pivot (see PivotingPlan._gripper_pivot).
GRIPPER_PIVOT_CANDIDATES = 4
# Gripper pivot turns tried first [rad]: at f_nP the object trails the turning gripper by the angle
# where gravity's torque overcomes the pads' torsional friction (~0.09 rad in exp. 1, from the tactile
# torque), and the executor calls a pivot that turned under half its plan not happened; exp. 1's
# smallest feasible turn, 0.14 rad, turned P_A 0.008 rad in the plant's fingers, 0.21 rad turned it 0.16.
SLIDING_TURN = 0.2
MIN_CANDIDATE_ITERATIONS = 2000
# Tolerance of the pivoting constraint c_p (grasp point held fixed) [m].
GRASP_POINT_TOLERANCE = 0.005


def combine_orientations(
    T_world_object0: np.ndarray, T_object_grasp_v: np.ndarray, p_world_grasp0: np.ndarray
) -> np.ndarray:
    """Gripper target of the pivot: R_g^b = R_o^b(q~0) R_g^o(q_v) (4.4), at the current grasp point."""
    T = np.eye(4)
    T[:3, :3] = T_world_object0[:3, :3] @ T_object_grasp_v[:3, :3]
    T[:3, 3] = p_world_grasp0
    return T


class PivotingPlan:
    """Algorithm 1: standard plan, else vertical object pivot, else gripper pivot + fixed-grasp plan."""

    def __init__(self, planner: ManipulatorPlanner) -> None:
        self.planner = planner
        self.robot = planner.robot
        self.world = planner.world

    def pivot_offered(self) -> str | None:
        """Why pivoting is not offered (None when it is): no held object or grasp near the CoM."""
        held = self.world.held
        if held is None:
            return "no object is held"
        if np.linalg.norm(held.com_grasp0[:2]) < MIN_COM_DISTANCE:
            return f"grasp is within {MIN_COM_DISTANCE} m of the centre of mass"
        return None

    def __call__(
        self,
        q0: np.ndarray,
        T_world_goal: np.ndarray,
        theta0: float = 0.0,
        constraints: Sequence[PathConstraint] = (),
    ) -> PivotResult:
        """PivotingPlan(q0, T_d^b, r_s, r_v, c_t) for arm q0 (n,) [rad] with the virtual joint at theta0 [rad]."""
        q_tilde = self.robot.full_q(q0, theta0, self._opening())  # lines 2-4
        try:  # line 5
            plan = self.planner.plan(
                q_tilde, T_world_goal, Target.OBJECT, Model.STANDARD, constraints
            )
            return PivotResult((plan.segment,), "standard")  # lines 6-8
        except PlanningError as error:
            why = self.pivot_offered()
            if why is not None:
                raise PivotNotOfferedError(why, error) from error
        started = time.perf_counter()
        theta_v = self.vertical_object_pivoting(q_tilde)  # line 10
        if abs(theta_v - theta0) >= VERTICAL_PIVOT_THRESHOLD:
            q_tilde[self.robot.index.pivot] = theta_v
            try:  # line 11
                plan = self.planner.plan(
                    q_tilde, T_world_goal, Target.OBJECT, Model.STANDARD, constraints
                )
                hold = self._hold(q0, theta0, theta_v, time.perf_counter() - started)
                return PivotResult((hold, plan.segment), "vertical_object_pivot")  # lines 12-14
            except PlanningError:
                pass
        q_tilde[self.robot.index.pivot] = theta_v
        return self._gripper_pivot(q_tilde, theta0, T_world_goal, constraints)  # lines 16-25

    def _pivot_speed(self) -> float:
        """The gripper pivot's virtual-joint speed limit: the task's planner setting, never past the robot's [rad/s]."""
        return min(self.planner.settings.pivot_speed or PIVOT_SPEED, PIVOT_SPEED)

    def _opening(self) -> float:
        """Finger opening while holding [m]."""
        return self.world.held.opening if self.world.held is not None else 0.04

    def vertical_object_pivoting(self, q_tilde: np.ndarray) -> float:
        """Virtual joint angle with the CoM below the grasp point at the current arm pose (4.1) [rad]."""
        R_world_grasp = self.robot.frame_pose(q_tilde, self.robot.grasp_frame)[:3, :3]
        return hanging_angle(R_world_grasp, self.world.held.com_grasp0)

    def _hold(self, q0: np.ndarray, theta0: float, theta_v: float, planning_time: float) -> Segment:
        """q_r1(t) = q0 while the object swings from theta0 to theta_v under gravity (m_r1 = 1)."""
        duration = max(abs(theta_v - theta0) / PIVOT_SPEED, 0.1)
        t = np.linspace(0.0, duration, max(int(np.ceil(abs(theta_v - theta0) / 0.01)), 2))
        pivot = theta0 + (theta_v - theta0) * t / duration
        valid = self._pivot_valid(self.robot.full_q(q0, theta0, self._opening()), ())
        swing = next((ti for ti, p in zip(t, pivot) if not valid(np.r_[q0, p])), None)
        if swing is not None:
            raise PathCheckError(float(swing), "collision of the swinging object")
        return constant_segment(
            "vertical_object_pivot", t, np.tile(q0, (len(t), 1)), pivot, PIVOTING, planning_time
        )

    def _gripper_pivot(
        self,
        q_tilde: np.ndarray,
        theta0: float,
        T_world_goal: np.ndarray,
        constraints: Sequence[PathConstraint],
    ) -> PivotResult:
        """Lines 16-25: r_v plan for a feasible angle, gripper pivot about the fixed grasp point, fixed plan.

        The thesis takes the angle q_v wherever the r_v plan of line 17 ends. A gripper pivot about
        a fixed grasp point is often out of reach for large turns, so we try each feasible r_v goal
        in turn, smallest turn first (turns under SLIDING_TURN last: the object would turn with the
        gripper instead of sliding), and keep the first whose lines 19-24 succeed. Line 17's path is
        never executed, only its end angle, so it is not planned on its own: lines 19-24 (pivot, then
        fixed grasp) are themselves an r_v path to that goal's angle, their success shows it exists.
        (A sampler rarely threads a narrow entry into a layer; the straight insertion does.)
        """
        active = self.planner.active(Model.AUGMENTED)
        goals = self.planner.goals(q_tilde, T_world_goal, Target.OBJECT, active, constraints)
        piv = self.robot.index.pivot
        # Turns that slide in the fingers first, each group smallest turn first.
        goals.sort(
            key=lambda q: (abs(q[piv] - q_tilde[piv]) < SLIDING_TURN, abs(q[piv] - q_tilde[piv]))
        )
        error: PlanningError | None = None
        candidates = goals[:GRIPPER_PIVOT_CANDIDATES]
        # The candidates share one request's iteration budget, so a hopeless pivot costs no more than one plan.
        budget = max(self.planner.settings.iterations // len(candidates), MIN_CANDIDATE_ITERATIONS)
        for q_v in candidates:  # lines 17-18
            try:
                return self._pivot_then_fixed(
                    q_tilde.copy(), theta0, q_v, T_world_goal, constraints, budget
                )
            except PlanningError as failure:
                error = failure
        raise error

    def _pivot_then_fixed(
        self,
        q_tilde: np.ndarray,
        theta0: float,
        q_v: np.ndarray,
        T_world_goal: np.ndarray,
        constraints: Sequence[PathConstraint],
        iterations: int,
    ) -> PivotResult:
        """Lines 19-24 for the relative angle of q_v; an OMPL fixed-grasp plan gets `iterations`."""
        started = time.perf_counter()
        T_world_grasp0 = self.robot.frame_pose(q_tilde, self.robot.grasp_frame)
        c_p = [
            *constraints,
            GraspPointBox(T_world_grasp0[:3, 3], np.full(3, GRASP_POINT_TOLERANCE)),
        ]  # line 19
        T_object_grasp_v = np.linalg.inv(self.world.held.T_grasp_object0) @ rot_z(
            -q_v[self.robot.index.pivot]
        )
        T_g = combine_orientations(
            self.world.object_pose(q_tilde), T_object_grasp_v, T_world_grasp0[:3, 3]
        )  # line 20
        pivot_segment = self._pivot_segment(q_tilde, theta0, T_g, c_p, started)  # line 21
        q_tilde[self.robot.index.arm] = pivot_segment.q_end  # line 22
        # Algorithm 1 leaves q~0.end() at the vertical angle; after the gripper pivot the relative
        # angle is the one of q_v (the object stayed vertical while the gripper turned to (4.4)),
        # so the fixed-grasp plan starts from the angle actually reached.
        q_tilde[self.robot.index.pivot] = pivot_segment.pivot_end
        fixed = self._fixed_grasp(q_tilde, T_world_goal, constraints, iterations)  # lines 23-24
        return PivotResult((pivot_segment, fixed), "gripper_pivot")

    def _fixed_grasp(
        self,
        q_tilde: np.ndarray,
        T_world_goal: np.ndarray,
        constraints: Sequence[PathConstraint],
        iterations: int,
    ) -> Segment:
        """Lines 23-24: plan(q~, T_d^b, 'obj', c_t, r_s), as a straight Cartesian move when that is free.

        After the gripper pivot at the pre-place the object only has to go straight into the facing.
        Through a narrow entry a sampler rarely finds that line, so the straight move of the object
        (orientation held, IK continuation) is tried first and OMPL only when it is blocked.
        """
        try:
            return self._straight_fixed(q_tilde, T_world_goal, constraints)
        except PlanningError:
            planner = replace(
                self.planner, settings=replace(self.planner.settings, iterations=iterations)
            )
            return planner.plan(
                q_tilde,
                T_world_goal,
                Target.OBJECT,
                Model.STANDARD,
                constraints,
                kind="fixed_grasp",
            ).segment

    def _straight_fixed(
        self, q_tilde: np.ndarray, T_world_goal: np.ndarray, constraints: Sequence[PathConstraint]
    ) -> Segment:
        """The object along the SE(3) geodesic to T_d^b in a fixed grasp (m = 0), timed and re-checked."""
        started = time.perf_counter()
        arm, piv = self.robot.index.arm, self.robot.index.pivot
        frame, T_goal = self.planner.goal_frame(T_world_goal, Target.OBJECT)
        valid = self.planner.validity(q_tilde, arm, constraints)
        path = cartesian_path(
            self.robot, frame, q_tilde, T_goal, arm, lambda q: valid(q[arm]), self.planner.ik
        )
        check = self.planner.goal_check
        if check is not None and not check(path[-1]):
            raise GoalRejectedError(frame, T_goal, 1, getattr(check, "description", "goal check"))
        timing = self.planner.timed(path, valid)
        return constant_segment(
            "fixed_grasp",
            timing.t,
            timing.q,
            np.full(len(timing.t), q_tilde[piv]),
            SLIPPING_AVOIDANCE,
            time.perf_counter() - started,
        )

    def _pivot_valid(self, q_template: np.ndarray, constraints: Sequence[PathConstraint]):
        """Validity of x = (arm (n,), virtual joint) during a pivot: collision-free, constraints met."""
        arm, piv, n = self.robot.index.arm, self.robot.index.pivot, self.robot.n_arm

        def valid(x: np.ndarray) -> bool:
            q = q_template.copy()
            q[arm], q[piv] = x[:n], x[n]
            return not self.world.in_collision(q) and all(c(self.robot, q) for c in constraints)

        return valid

    def _pivot_segment(
        self,
        q_tilde: np.ndarray,
        theta0: float,
        T_g: np.ndarray,
        c_p: Sequence[PathConstraint],
        started: float,
    ) -> Segment:
        """Gripper pivoting q_r1(t) with the grasp point fixed (m_r1 = 1), timed with the pivot rate limited.

        The object hangs vertical throughout, so the virtual joint follows the arm; a vertical object
        pivot from theta0 (if any) comes first, with the arm still.
        """
        valid = self._pivot_valid(q_tilde, c_p)
        arm = self.robot.index.arm
        hanging = lambda q: valid(np.r_[q[arm], self.vertical_object_pivoting(q)])  # noqa: E731
        path = cartesian_path(
            self.robot, self.robot.grasp_frame, q_tilde, T_g, arm, hanging, self.planner.ik
        )
        pivots = np.unwrap(np.r_[theta0, [self.vertical_object_pivoting(q) for q in path]])
        joint_path = np.c_[np.vstack([path[:1, arm], path[:, arm]]), pivots]
        v_max = np.r_[self.robot.velocity_limits, self._pivot_speed()]
        a_max = np.r_[self.robot.acceleration_limits, PIVOT_ACCELERATION]
        bounds = (np.r_[self.robot.lower, -2 * np.pi], np.r_[self.robot.upper, 2 * np.pi])
        timed = time_path(joint_path, v_max, a_max, waypoint_step=0.01, bounds=bounds)
        check_timed_path(timed.t, timed.q, timed.qd, *bounds, v_max, valid)
        n = self.robot.n_arm
        return constant_segment(
            "gripper_pivot",
            timed.t,
            timed.q[:, :n],
            timed.q[:, n],
            PIVOTING,
            time.perf_counter() - started,
        )


@skill("pivot_move", role="motion_planning")
class PivotMove(MotionPlanningSkill):
    """Move the held object to the pre-place or place pose, pivoting in the fingers when needed (Alg. 1)."""

    Params = PivotMoveParams

    def plan(
        self, planner: ManipulatorPlanner, q0: np.ndarray, theta0: float, T_world_goal: np.ndarray
    ) -> PivotResult:
        """Algorithm 1 for one request; the task planner gets it through the registry (PivotAwarePlan)."""
        return PivotingPlan(planner)(q0, T_world_goal, theta0)
