"""The planners of a grasp chain's requests, each in its collision world (4.3, 4.5).

ChainRequests dispatches one request by its motion: standard plans with the pivot fixed (R1-R3),
Algorithm 1's pivot-aware move (R4, R5) and the vertical-object planner (4.1). Every request gets
its own seeded planner, so a chain re-planned from the same start gives the same segments.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace
from typing import TYPE_CHECKING

import numpy as np

from runner.planning.cell_scene import approach_opening, held_object, resting_box
from runner.planning.exceptions import NoPathError
from runner.planning.ik import MARGIN_IK, IKSettings
from runner.planning.manipulator_planner import ManipulatorPlanner, Model, Target
from runner.planning.pivot_aware import PivotResult
from runner.planning.plan_request import PlanRequest
from runner.planning.pose_spread import SpreadCheck, spread_corners
from runner.planning.preplace import fixed_grasp_preplace
from runner.planning.retreat import RetreatCheck
from runner.planning.vertical_object_planner import VerticalObjectPlanner
from runner.robot import Robot
from runner.world import World

if TYPE_CHECKING:
    from runner.planning.grasp_chain import GraspProblem


def _retrying(
    attempts: int, planner: ManipulatorPlanner, call: Callable[[], PivotResult]
) -> PivotResult:
    """Run a request, re-seeding the sampler after a timeout; other failures are final."""
    for _ in range(attempts - 1):
        try:
            return call()
        except NoPathError:
            planner.settings = replace(planner.settings, seed=planner.settings.seed + 1000)
    return call()


class ChainRequests:
    """Plans single requests of one grasp candidate's chain; `robust` pushes R1-R3's goals off
    the joint limits and spread-checks R1's."""

    def __init__(self, problem: GraspProblem, robot: Robot) -> None:
        self.p = problem
        self.robot = robot
        self.held = held_object(problem.product, problem.grasp)
        self.approach_opening = approach_opening(problem.product, problem.grasp, problem.cell)
        resting = resting_box(problem.product, problem.T_base_object)
        self.free_world = World(robot, [*problem.obstacles, resting])
        self.holding_world = World(robot, problem.obstacles, self.held)
        self.worlds = {r.name: self.world(r) for r in problem.requests}
        # R5 must end where the released gripper can back out to the pre-place distance again.
        self.retreat = RetreatCheck(robot, World(robot, problem.obstacles), problem.preplace_offset)
        self.spread = spread_check(problem, robot)
        self.robust = False

    def world(self, request: PlanRequest) -> World:
        """The collision world of a request: held product or not, transfer clearance or none."""
        world = self.holding_world if request.holding else self.free_world
        return world.with_clearance(self.p.clearance) if request.clearance else world

    def planner(
        self,
        world: World,
        salt: int,
        goal_check: Callable[[np.ndarray], bool] | None = None,
        ik: IKSettings = IKSettings(),
    ) -> ManipulatorPlanner:
        """A seeded planner for one request."""
        seed = self.p.settings.seed + salt
        return ManipulatorPlanner(
            self.robot,
            world,
            replace(self.p.settings, seed=seed),
            ik=ik,
            rng=np.random.default_rng(seed),
            goal_check=goal_check,
        )

    def standard(
        self,
        name: str,
        q: np.ndarray,
        theta: float,
        T: np.ndarray,
        world: World,
        opening: float,
        salt: int,
        goal_check: Callable[[np.ndarray], bool] | None = None,
    ) -> PivotResult:
        """A gripper-goal request with the pivot fixed (R1-R3); `robust`: its goals off the joint limits."""
        planner = self.planner(
            world, salt, goal_check, ik=MARGIN_IK if self.robust else IKSettings()
        )

        def call() -> PivotResult:
            q_start = self.robot.full_q(q, theta, opening)
            plan = planner.plan(q_start, T, Target.GRIPPER, Model.STANDARD, kind=name)
            return PivotResult((plan.segment,), "standard")

        return _retrying(self.p.attempts, planner, call)

    def fixed_pivot(
        self, r: PlanRequest, q: np.ndarray, theta: float, T: np.ndarray, salt: int
    ) -> PivotResult:
        """A free or held request (R1-R3); `robust` and spread-checked: to a pre-grasp whose
        approach and lift hold up over the pose spread."""
        check = self.spread if self.robust and r.spread_check else None
        opening = self.held.opening if r.holding else self.approach_opening
        return self.standard(r.name, q, theta, T, self.worlds[r.name], opening, salt, check)

    def pivot_aware(
        self, r: PlanRequest, q: np.ndarray, theta: float, T: np.ndarray, salt: int
    ) -> PivotResult:
        """An object-goal request through Algorithm 1 (R4, R5), to a place the gripper can retreat
        from when retreat-checked; a deferred vertical object pivot is left to the next request
        (runner.planning.preplace)."""
        planner = self.planner(self.worlds[r.name], salt, self.retreat if r.retreat_check else None)
        result = _retrying(
            self.p.attempts, planner, lambda: self.p.pivot_aware(planner, q, theta, T)
        )
        if not r.defer_vertical_pivot or result.branch != "vertical_object_pivot":
            return result
        q_tilde = self.robot.full_q(q, theta, self.held.opening)
        return _retrying(
            self.p.attempts,
            planner,
            lambda: PivotResult((fixed_grasp_preplace(planner, q_tilde, T),), "standard"),
        )

    def request(
        self, r: PlanRequest, q: np.ndarray, theta: float, T: np.ndarray, index: int
    ) -> PivotResult:
        """Dispatch one request of the chain to the right planner and world by its motion."""
        if r.motion == "pivot_aware":
            return self.pivot_aware(r, q, theta, T, index)
        if r.motion == "vertical_object":
            return self.vertical_object(r, q, theta, T, index)
        return self.fixed_pivot(r, q, theta, T, index)

    def vertical_object(
        self, r: PlanRequest, q: np.ndarray, theta: float, T: np.ndarray, salt: int
    ) -> PivotResult:
        """An object-goal request through the planner of 4.1: the product hangs vertical all the
        way, pivoting wherever the virtual joint turns faster than 0.01 rad/s (per sample)."""
        planner = self.planner(self.worlds[r.name], salt)
        q_tilde = self.robot.full_q(q, theta, self.held.opening)
        plan = VerticalObjectPlanner(planner).plan_from(q_tilde, T)
        return PivotResult((plan.segment,), "vertical_object")


def spread_check(problem: GraspProblem, robot: Robot) -> SpreadCheck:
    """The pose-spread check of one grasp candidate (runner.planning.pose_spread)."""
    s = problem.spread
    corners = tuple(spread_corners(s.xy, s.yaw))
    return SpreadCheck(
        robot,
        problem.T_base_object,
        problem.grasp.pregrasp.pose.matrix(),
        problem.grasp.pose.matrix(),
        problem.lift_height,
        corners,
        s.joint_margin,
    )
