"""The `plan` function of Algorithm 1: IK + OMPL + TOPPRA + dense re-check for one goal pose."""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from enum import Enum

import numpy as np

from runner.planning.exceptions import (
    GoalInCollisionError,
    GoalRejectedError,
    NoHeldObjectError,
    PathCheckError,
    StartInCollisionError,
    UnreachablePoseError,
)
from runner.planning.ik import IKSettings, ik_solutions
from runner.planning.motion_planner import PlannerSettings, straight_or_planned
from runner.planning.path_constraint import PathConstraint, all_satisfied
from runner.planning.reach import arm_reach
from runner.planning.segment import SLIPPING_AVOIDANCE, Segment, constant_segment
from runner.planning.timing import TimedPath, time_path
from runner.planning.trajectory_check import check_timed_path
from runner.robot import PIVOT_FRAME, Robot
from runner.world import World

# Virtual-joint values seeding the r_v goal IK [rad].
PIVOT_SEEDS = np.linspace(-np.pi, np.pi, 12, endpoint=False)
# IK rounds before a goal whose solutions all collide is declared in collision.
GOAL_ROUNDS = 6
# Division of the OMPL check step when re-planning after a failed dense re-check.
REFINE = 4
# Goals a goal check accepts before the rest are left unchecked (each check can cost a Cartesian path).
CHECKED_GOALS = 3


class Target(str, Enum):
    """What the goal pose is the pose of: the object ('obj') or the gripper ('grip')."""

    OBJECT = "obj"
    GRIPPER = "grip"


class Model(str, Enum):
    """Kinematic model used while planning: r_s (pivot fixed) or r_v (pivot free)."""

    STANDARD = "r_s"
    AUGMENTED = "r_v"


@dataclass(frozen=True)
class Plan:
    """A planned path in augmented coordinates (untimed; `path` [n, nq]) and its timing."""

    path: np.ndarray
    segment: Segment | None


@dataclass(eq=False)
class ManipulatorPlanner:
    """Plans single requests in one world; owns its random generator (seeded).

    goal_check: an extra test a collision-free goal configuration must pass (e.g. the place must
    be left again, runner.planning.retreat); None accepts every one.
    """

    robot: Robot
    world: World
    settings: PlannerSettings = PlannerSettings()
    ik: IKSettings = IKSettings()
    rng: np.random.Generator = field(default_factory=lambda: np.random.default_rng(0))
    goal_check: Callable[[np.ndarray], bool] | None = None

    def active(self, model: Model) -> np.ndarray:
        """Coordinates planned: the n arm joints, plus the pivot for r_v."""
        idx = self.robot.index
        return idx.arm if model == Model.STANDARD else np.r_[idx.arm, idx.pivot]

    def validity(
        self, q_template: np.ndarray, active: np.ndarray, constraints: Sequence[PathConstraint] = ()
    ) -> Callable[[np.ndarray], bool]:
        """State validity on the active coordinates: collision-free and constraints met."""

        in_collision = self.world.in_collision

        def valid(x: np.ndarray) -> bool:
            q = q_template.copy()
            q[active] = x
            return not in_collision(q) and all_satisfied(constraints, self.robot, q)

        def free(x: np.ndarray) -> bool:  # the same test without constraints, a call less
            q = q_template.copy()
            q[active] = x
            return not in_collision(q)

        return valid if constraints else free

    def goal_frame(self, T_world_target: np.ndarray, target: Target) -> tuple[str, np.ndarray]:
        """Frame to put at a pose: the pivot frame for object goals, the grasp frame for gripper goals."""
        if target == Target.GRIPPER:
            return self.robot.grasp_frame, T_world_target
        if self.world.held is None:
            raise NoHeldObjectError("an object goal")
        return PIVOT_FRAME, T_world_target @ np.linalg.inv(self.world.held.T_grasp_object0)

    def seeds(self, q0: np.ndarray, active: np.ndarray) -> list[np.ndarray]:
        """IK templates: q0, and for r_v q0 with the virtual joint on a grid, so that every relative
        angle gets its own nearby solutions (uniform restarts rarely find the natural ones)."""
        pivot = self.robot.index.pivot
        if pivot not in active:
            return [q0]
        return [np.where(np.arange(len(q0)) == pivot, theta, q0) for theta in PIVOT_SEEDS]

    def goals(
        self,
        q0: np.ndarray,
        T_world_target: np.ndarray,
        target: Target,
        active: np.ndarray,
        constraints: Sequence[PathConstraint],
    ) -> list[np.ndarray]:
        """Collision-free IK solutions (augmented q), nearest first; raises unreachable / collision-at-goal.

        When every solution of a round collides, further rounds draw fresh random restarts: free
        solutions near obstacles are rare but often exist. Free solutions the goal check rejects get
        one more round only: the check (a retreat) fails for a whole neighbourhood, not by chance.
        """
        frame, T_goal = self.goal_frame(T_world_target, target)
        seeds = self.seeds(q0, active)
        settings = self.ik if len(seeds) == 1 else replace(self.ik, restarts=4, solutions=2)
        solutions: list[np.ndarray] = []
        rejected = 0
        for round_index in range(GOAL_ROUNDS):
            found = [
                q
                for seed in seeds
                for q in ik_solutions(self.robot, frame, T_goal, seed, active, self.rng, settings)
            ]
            solutions += found
            free = [
                q
                for q in found
                if not self.world.in_collision(q) and all_satisfied(constraints, self.robot, q)
            ]
            free.sort(key=lambda q: float(np.linalg.norm(q[active] - q0[active])))
            accepted = free if self.goal_check is None else self.checked(free)
            if accepted:
                return accepted
            rejected += len(free)
            if not solutions:
                raise self.unreachable(frame, T_goal)
            if rejected and round_index >= 1:
                break
        if rejected:
            raise GoalRejectedError(
                frame, T_goal, rejected, getattr(self.goal_check, "description", "goal check")
            )
        raise GoalInCollisionError(
            frame,
            T_goal,
            self.world.colliding_pairs(solutions[0]),
            self.world.common_collisions(solutions),
        )

    def unreachable(self, frame: str, T_goal: np.ndarray) -> UnreachablePoseError:
        """The error for a pose no IK solution reaches, with its distance from the shoulder and the reach."""
        reach = arm_reach(self.robot, frame)
        return UnreachablePoseError(
            frame, T_goal, reach.shoulder, reach.distance(T_goal), reach.radius
        )

    def checked(self, goals: list[np.ndarray]) -> list[np.ndarray]:
        """The first CHECKED_GOALS of `goals` (in order) that pass the goal check."""
        accepted: list[np.ndarray] = []
        for q in goals:
            if len(accepted) == CHECKED_GOALS:
                break
            if self.goal_check(q):
                accepted.append(q)
        return accepted

    def plan_path(
        self,
        q0: np.ndarray,
        goals: list[np.ndarray],
        active: np.ndarray,
        constraints: Sequence[PathConstraint] = (),
        refine: int = 1,
        iterations: int | None = None,
    ) -> np.ndarray:
        """Augmented path [n, nq] from q0 to one of the goals (a straight line when it is free).

        refine > 1 divides the validity-check step, for a re-plan after a failed dense re-check;
        iterations overrides the settings' planner iteration budget.
        """
        if self.world.in_collision(q0):
            raise StartInCollisionError(
                q0, self.world.colliding_pairs(q0), self.world.collisions(q0)
            )
        valid = self.validity(q0, active, constraints)
        settings = replace(
            self.settings,
            check_step=self.settings.check_step / refine,
            iterations=iterations or self.settings.iterations,
        )
        sub = straight_or_planned(
            valid,
            self.robot.augmented.lowerPositionLimit[active],
            self.robot.augmented.upperPositionLimit[active],
            q0[active],
            [g[active] for g in goals],
            settings,
        )
        path = np.tile(q0, (len(sub), 1))
        path[:, active] = sub
        return path

    def timed(self, path: np.ndarray, valid: Callable[[np.ndarray], bool]) -> TimedPath:
        """TOPPRA timing of the arm part of an augmented path, densified until the re-check passes."""
        arm = self.robot.index.arm
        last: PathCheckError | None = None
        for waypoint_step in (0.05, 0.01):
            timed = time_path(
                path[:, arm],
                self.robot.velocity_limits,
                self.robot.acceleration_limits,
                waypoint_step=waypoint_step,
                bounds=(self.robot.lower, self.robot.upper),
            )
            try:
                check_timed_path(
                    timed.t,
                    timed.q,
                    timed.qd,
                    self.robot.lower,
                    self.robot.upper,
                    self.robot.velocity_limits,
                    valid,
                )
                return timed
            except PathCheckError as error:
                last = error
        raise last

    def plan(
        self,
        q0: np.ndarray,
        T_world_target: np.ndarray,
        target: Target,
        model: Model,
        constraints: Sequence[PathConstraint] = (),
        kind: str = "standard",
        timed: bool = True,
    ) -> Plan:
        """Algorithm 1's plan(q~0, T, 'obj'|'grip', c_t, r_s|r_v); raises a PlanningError on failure."""
        started = time.perf_counter()
        active = self.active(model)
        goals = self.goals(q0, T_world_target, target, active, constraints)
        if not timed:
            return Plan(self.plan_path(q0, goals, active, constraints), None)
        return self.timed_plan(q0, goals, active, constraints, kind, started)

    def plan_to_configuration(self, q0: np.ndarray, q_goal: np.ndarray, kind: str) -> Plan:
        """A timed arm path (pivot fixed) from q0 to the configuration q_goal (augmented q); raises a
        PlanningError on failure (e.g. StartInCollisionError, NoPathError)."""
        goal = [np.asarray(q_goal, float)]
        return self.timed_plan(q0, goal, self.active(Model.STANDARD), (), kind, time.perf_counter())

    def timed_plan(
        self,
        q0: np.ndarray,
        goals: list[np.ndarray],
        active: np.ndarray,
        constraints: Sequence[PathConstraint],
        kind: str,
        started: float,
    ) -> Plan:
        """A path on the `active` coordinates to one of `goals`, its arm part timed and re-checked."""
        path = self.plan_path(q0, goals, active, constraints)
        # r_s keeps the pivot where q0 has it, so the arm alone decides validity of timed samples.
        valid = self.validity(q0, self.robot.index.arm, constraints)
        try:
            timing = self.timed(path, valid)
        except PathCheckError:
            # OMPL checks motions every check_step; the dense re-check is finer and may find a
            # state in between that is invalid: re-plan once with a finer OMPL resolution.
            path = self.plan_path(q0, goals, active, constraints, refine=REFINE)
            timing = self.timed(path, valid)
        pivot = np.full(len(timing.t), q0[self.robot.index.pivot])
        segment = constant_segment(
            kind, timing.t, timing.q, pivot, SLIPPING_AVOIDANCE, time.perf_counter() - started
        )
        return Plan(path, segment)
