"""The gripper pivoting planner of section 4.1: the held object hangs vertical through the whole motion.

The virtual joint is not planned: it follows from the arm configuration as the angle that puts
the estimated CoM below the grasp point (the minimiser of (4.1)). Start and goal relative angles
alpha (= virtual joint, 0 = the catalogued grasp) may be fixed or free. The control modality
switch marks pivoting wherever the virtual joint turns faster than 0.01 rad/s. Equal fixed start
and goal angles are first tried on a level path that keeps the angle (no pivot at all).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, replace
from typing import NamedTuple

import numpy as np

from runner.planning.exceptions import ConstrainedPathError, GoalInCollisionError, PathCheckError
from runner.planning.geodesic_path import cartesian_path
from runner.planning.manipulator_planner import REFINE, ManipulatorPlanner, Model, Target
from runner.planning.motion_planner import straight_or_planned
from runner.planning.path_constraint import GraspAxisTilt
from runner.planning.segment import Segment
from runner.planning.timing import densify, time_path
from runner.planning.trajectory_check import check_timed_path
from runner.robot import PIVOT_ACCELERATION, PIVOT_SPEED, hanging_angle, rot_z

# Section 4.1: below this virtual-joint speed the slipping avoidance is active [rad/s].
SWITCH_THRESHOLD = 0.01
# The grasp axis may tilt this far from horizontal, so the hanging object stays near vertical [rad].
MAX_AXIS_TILT = 0.35
# A level path carries the object this far [m] above the higher of its start and its goal.
LEVEL_CLEARANCE = 0.05


class Switch(NamedTuple):
    """A modality switch event: time [s] and the modality from then on (0 SA, 1 GP)."""

    t: float
    modality: int


@dataclass(frozen=True)
class VerticalObjectPlan:
    """One timed trajectory with per-sample modality, the relative angles chosen and the switch events."""

    segment: Segment
    alpha_start: float
    alpha_goal: float
    switches: tuple[Switch, ...]
    planning_time: float


def modality_switches(
    t: np.ndarray, pivot: np.ndarray, threshold: float = SWITCH_THRESHOLD
) -> tuple[np.ndarray, tuple[Switch, ...]]:
    """Per-sample modality (1 where |d pivot/dt| > threshold [rad/s]) and the switch events (4.1)."""
    speed = np.abs(np.gradient(pivot, t)) if len(t) > 1 else np.zeros(len(t))
    modes = (speed > threshold).astype(int)
    events = [Switch(float(t[0]), int(modes[0]))]
    events += [Switch(float(t[i]), int(modes[i])) for i in np.flatnonzero(np.diff(modes)) + 1]
    return modes, tuple(events)


class VerticalObjectPlanner:
    """Plans pick-to-place motions of a hanging object in the 7-D arm space."""

    def __init__(self, planner: ManipulatorPlanner) -> None:
        self.planner = planner
        self.robot = planner.robot
        self.world = planner.world
        self.constraints = (GraspAxisTilt(MAX_AXIS_TILT),)

    def theta(self, q: np.ndarray) -> float:
        """Hanging virtual joint angle at augmented q [rad]."""
        R = self.robot.frame_pose(q, self.robot.grasp_frame)[:3, :3]
        return hanging_angle(R, self.world.held.com_grasp0)

    def hanging(self, arm: np.ndarray, q_template: np.ndarray) -> np.ndarray:
        """Augmented q for arm angles (n,) with the object hanging."""
        q = q_template.copy()
        q[self.robot.index.arm] = arm
        q[self.robot.index.pivot] = self.theta(q)
        return q

    def valid(self, q_template: np.ndarray):
        """Arm-space validity: hanging object and robot collision-free, grasp axis near horizontal."""

        def check(arm: np.ndarray) -> bool:
            q = self.hanging(arm, q_template)
            return not self.world.in_collision(q) and all(
                c(self.robot, q) for c in self.constraints
            )

        return check

    def configurations(
        self, T_world_object: np.ndarray, alpha: float | None, q_seed: np.ndarray
    ) -> list[np.ndarray]:
        """Valid augmented configurations holding the object at a pose with relative angle alpha (or any)."""
        if alpha is None:
            solutions = self.planner.goals(
                q_seed,
                T_world_object,
                Target.OBJECT,
                self.planner.active(Model.AUGMENTED),
                self.constraints,
            )
        else:
            T_grasp = (
                T_world_object @ np.linalg.inv(self.world.held.T_grasp_object0) @ rot_z(-alpha)
            )
            solutions = self.planner.goals(
                q_seed,
                T_grasp,
                Target.GRIPPER,
                self.planner.active(Model.STANDARD),
                self.constraints,
            )
            for q in solutions:
                q[self.robot.index.pivot] = alpha
        # The object must hang there: only solutions whose alpha is the hanging angle are physical.
        hanging = [
            q
            for q in solutions
            if abs(np.angle(np.exp(1j * (self.theta(q) - q[self.robot.index.pivot])))) < 0.05
        ]
        if not hanging:
            raise GoalInCollisionError(
                self.robot.grasp_frame,
                T_world_object,
                [("held_object", "not hanging vertical")],
                ["no collision-free solution lets the held object hang vertical"],
            )
        return hanging

    def plan(
        self,
        T_world_start: np.ndarray,
        T_world_goal: np.ndarray,
        alpha_start: float | None,
        alpha_goal: float | None,
        q_seed: np.ndarray,
    ) -> VerticalObjectPlan:
        """Pick the object resting at T_world_start and place it at T_world_goal, hanging throughout."""
        started = time.perf_counter()
        starts = self.configurations(T_world_start, alpha_start, q_seed)
        goals = self.configurations(T_world_goal, alpha_goal, starts[0])
        arm = self.robot.index.arm
        valid = self.valid(starts[0])
        level = None
        if alpha_start is not None and alpha_start == alpha_goal:
            level = self._level_path(valid, starts[0], goals[0])
        try:
            path = (
                level
                if level is not None
                else self._path(valid, starts[0][arm], [g[arm] for g in goals])
            )
            segment = self._timed(path, starts[0], valid, time.perf_counter() - started)
        except (
            PathCheckError
        ):  # as in ManipulatorPlanner.plan: re-plan with a finer OMPL resolution
            path = self._path(valid, starts[0][arm], [g[arm] for g in goals], REFINE)
            segment = self._timed(path, starts[0], valid, time.perf_counter() - started)
        _, switches = modality_switches(segment.t, segment.pivot)
        return VerticalObjectPlan(
            segment,
            float(segment.pivot[0]),
            float(segment.pivot[-1]),
            switches,
            time.perf_counter() - started,
        )

    def plan_from(
        self, q_start: np.ndarray, T_world_goal: np.ndarray, alpha_goal: float | None = None
    ) -> VerticalObjectPlan:
        """From the held object's current augmented configuration q_start to T_world_goal
        (object frame, world), hanging throughout: the transfer of a chain (4.5) after the lift."""
        started = time.perf_counter()
        goals = self.configurations(T_world_goal, alpha_goal, q_start)
        arm = self.robot.index.arm
        valid = self.valid(q_start)
        try:
            path = self._path(valid, q_start[arm], [g[arm] for g in goals])
            segment = self._timed(path, q_start, valid, time.perf_counter() - started)
        except PathCheckError:  # as in plan: a finer OMPL resolution
            path = self._path(valid, q_start[arm], [g[arm] for g in goals], REFINE)
            segment = self._timed(path, q_start, valid, time.perf_counter() - started)
        _, switches = modality_switches(segment.t, segment.pivot)
        pivot = segment.pivot
        elapsed = time.perf_counter() - started
        return VerticalObjectPlan(segment, float(pivot[0]), float(pivot[-1]), switches, elapsed)

    def _path(
        self, valid, start: np.ndarray, goals: list[np.ndarray], refine: int = 1
    ) -> np.ndarray:
        """Arm path (m, n): straight when free, else OMPL (check step divided by refine)."""
        settings = replace(
            self.planner.settings, check_step=self.planner.settings.check_step / refine
        )
        return straight_or_planned(
            valid, self.robot.lower, self.robot.upper, start, goals, settings
        )

    def _level_path(self, valid, start: np.ndarray, goal: np.ndarray) -> np.ndarray | None:
        """Arm path (m, n) that keeps the relative angle: up, across, down, the gripper only turning
        about the vertical (a screw about a vertical axis keeps the grasp axis' tilt, hence the
        hanging angle); None when no such path is collision-free (then the planner's own path).

        Equal start and goal angles need no pivot (the thesis' grey cells, fig. 4.6); a path planned
        in joint space tilts the gripper on the way and made the object pivot nearly throughout.
        """
        frame, arm = self.robot.grasp_frame, self.robot.index.arm
        T_start = self.robot.frame_pose(start, frame)
        T_goal = self.robot.frame_pose(goal, frame)
        height = max(T_start[2, 3], T_goal[2, 3]) + LEVEL_CLEARANCE
        legs = [T_start.copy(), T_goal.copy(), T_goal]
        legs[0][2, 3] = legs[1][2, 3] = height
        active = self.planner.active(Model.STANDARD)
        path = [start[None]]
        try:
            for T in legs:
                q0 = path[-1][-1]
                path.append(
                    cartesian_path(self.robot, frame, q0, T, active, lambda q: valid(q[arm]))[1:]
                )
        except ConstrainedPathError:
            return None
        return np.vstack(path)[:, arm]

    def _timed(
        self, path: np.ndarray, q_template: np.ndarray, valid, planning_time: float
    ) -> Segment:
        """TOPPRA over (arm, virtual joint) so the pivot speed stays under its limit; dense re-check."""
        dense = densify(path, 0.02)
        pivots = np.unwrap([self.theta(self.hanging(a, q_template)) for a in dense])
        v_max = np.r_[self.robot.velocity_limits, PIVOT_SPEED]
        a_max = np.r_[self.robot.acceleration_limits, PIVOT_ACCELERATION]
        bounds = (np.r_[self.robot.lower, -2 * np.pi], np.r_[self.robot.upper, 2 * np.pi])
        timed = time_path(np.c_[dense, pivots], v_max, a_max, waypoint_step=0.02, bounds=bounds)
        n = self.robot.n_arm
        check_timed_path(
            timed.t,
            timed.q[:, :n],
            timed.qd[:, :n],
            self.robot.lower,
            self.robot.upper,
            self.robot.velocity_limits,
            valid,
        )
        pivot = timed.q[:, n]
        modes, _ = modality_switches(timed.t, pivot)
        return Segment(
            "vertical_object",
            timed.t,
            timed.q[:, :n],
            pivot,
            int(modes.max(initial=0)),
            modes,
            planning_time,
        )
