"""Errors of the planners; each carries the data of the request that failed."""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np

from runner.exceptions import ShelfbotError


class PlanningError(ShelfbotError):
    """A planning request failed; `reason` is a short machine-readable cause."""

    reason = "planning_failed"


def _xyz(T: np.ndarray) -> list[float]:
    """Position of a pose, rounded to the millimetre, for messages [m]."""
    return np.round(np.asarray(T)[:3, 3], 3).tolist()


class UnreachablePoseError(PlanningError):
    """No IK solution within the joint limits reaches the pose.

    distance: the pose's distance from the arm's shoulder (joint `shoulder`) [m]; reach: the
    farthest the frame gets from it [m]. Within the reach, the orientation is what fails.
    """

    reason = "unreachable_pose"

    def __init__(
        self, frame: str, T_world_target: np.ndarray, shoulder: str, distance: float, reach: float
    ) -> None:
        self.frame = frame
        self.T_world_target = np.asarray(T_world_target)
        self.shoulder, self.distance, self.reach = shoulder, distance, reach
        where = (
            f"pose of {frame!r} at {_xyz(T_world_target)} m is {distance:.2f} m from the arm's "
            f"shoulder (joint {shoulder!r})"
        )
        if distance > reach:
            super().__init__(f"{where}, beyond the arm's reach of {reach:.2f} m")
        else:
            super().__init__(
                f"{where}, within the arm's reach of {reach:.2f} m, but no configuration within "
                f"the joint limits reaches it in this orientation"
            )


class GoalInCollisionError(PlanningError):
    """Every IK solution of the goal pose collides."""

    reason = "collision_at_goal"

    def __init__(
        self, frame: str, T_world_target: np.ndarray, pairs: list[tuple[str, str]], hits: list[str]
    ) -> None:
        self.frame = frame
        self.T_world_target = np.asarray(T_world_target)
        self.pairs = pairs
        self.hits = hits
        super().__init__(
            f"every IK solution for {frame!r} at {_xyz(T_world_target)} m collides: "
            f"{'; '.join(hits)}"
        )


class GoalRejectedError(PlanningError):
    """Every collision-free IK solution of the goal failed the planner's goal check (e.g. no retreat)."""

    reason = "goal_rejected"

    def __init__(self, frame: str, T_world_goal: np.ndarray, rejected: int, check: str) -> None:
        self.frame = frame
        self.T_world_goal = np.asarray(T_world_goal)
        self.rejected = rejected
        self.check = check
        super().__init__(
            f"all {rejected} collision-free solutions for {frame!r} at "
            f"{_xyz(T_world_goal)} m fail: {self.check}"
        )


class StartInCollisionError(PlanningError):
    """The start configuration collides."""

    reason = "collision_at_start"

    def __init__(self, q: np.ndarray, pairs: list[tuple[str, str]], hits: list[str]) -> None:
        self.q = np.asarray(q)
        self.pairs = pairs
        self.hits = hits
        super().__init__(f"start configuration collides: {'; '.join(hits[:4])}")


class NoPathError(PlanningError):
    """The planner found no collision-free path within its iteration budget (or its guard time)."""

    reason = "no_path_within_budget"

    def __init__(
        self, planner: str, iterations: int, timed_out: bool = False, time_limit: float = 0.0
    ) -> None:
        self.planner = planner
        self.iterations = iterations
        self.timed_out = timed_out
        self.time_limit = time_limit
        within = (
            f"the guard time of {time_limit:g} s (load-dependent)"
            if timed_out
            else f"{iterations} iterations"
        )
        super().__init__(f"{planner} found no collision-free path within {within}")


class ConstrainedPathError(NoPathError):
    """A path held on a constraint (the gripper pivot about the fixed grasp point) cannot be followed."""

    reason = "no_path_along_constraint"

    def __init__(self, frame: str, T_world_stuck: np.ndarray, progress: float) -> None:
        self.frame = frame
        self.T_world_stuck = np.asarray(T_world_stuck)
        self.progress = progress
        PlanningError.__init__(
            self,
            f"{frame!r} cannot follow its constrained path at "
            f"{np.round(self.T_world_stuck[:3, 3], 3).tolist()} m after "
            f"{100 * progress:.0f}% of the turn (joint limits or collision)",
        )
        self.planner, self.iterations, self.timed_out, self.time_limit = (
            "constrained path",
            0,
            False,
            0.0,
        )


class PathCheckError(PlanningError):
    """The timed path fails the dense re-check (collision or limit) at time t [s]."""

    reason = "timed_path_invalid"

    def __init__(self, t: float, what: str) -> None:
        self.t = t
        self.what = what
        super().__init__(f"timed path invalid at t={t:.3f} s: {what}")


class PivotNotOfferedError(PlanningError):
    """Pivoting was needed but is not offered (no held object, or grasp too close to the CoM)."""

    reason = "pivot_not_offered"

    def __init__(self, why: str, cause: PlanningError | None = None) -> None:
        self.why = why
        self.cause = cause
        super().__init__(f"standard plan failed ({cause}) and pivoting is not offered: {why}")


class NoHeldObjectError(PlanningError):
    """An object goal or the virtual joint was asked for while nothing is held."""

    reason = "no_held_object"

    def __init__(self, what: str) -> None:
        self.what = what
        super().__init__(f"{what} needs a held object, but the gripper holds none")


class UnknownPlannerError(PlanningError):
    """The configured OMPL planner does not exist."""

    reason = "unknown_planner"

    def __init__(self, name: str, valid: Iterable[str]) -> None:
        self.name = name
        self.valid = sorted(valid)
        super().__init__(f"unknown planner {name!r}; valid planners: {', '.join(self.valid)}")


class UnknownSelectionError(PlanningError):
    """The grasp selection rule does not exist."""

    reason = "unknown_selection"

    def __init__(self, name: str, valid: Iterable[str]) -> None:
        self.name = name
        self.valid = sorted(valid)
        super().__init__(f"unknown grasp selection {name!r}; valid: {', '.join(self.valid)}")


class NotPivotAwareError(ShelfbotError):
    """The skill registered for Algorithm 1 has no `plan(planner, q0, theta0, T_world_goal)`."""

    def __init__(self, skill: str, origin: str) -> None:
        self.skill = skill
        self.origin = origin
        super().__init__(
            f"skill {skill!r} from {origin} has no plan(planner, q0, theta0, T_world_goal) "
            f"method, so it cannot plan requests R4/R5 (Algorithm 1)"
        )


class WorkerLostError(PlanningError):
    """A planning worker process died (killed, out of memory) before it returned its grasp plans."""

    reason = "worker_lost"

    def __init__(self, job: str, cause: str) -> None:
        self.job, self.cause = job, cause
        super().__init__(
            f"a planning worker died while planning job {job!r} ({cause}); "
            f"the machine may be short of memory: try fewer --workers"
        )
