"""One grasp candidate planned through the pipeline's chain of requests (4.3, 4.5).

GraspChain plans the requests in order from home (or the problem's start), each from where the one
before ended: standard plans, the fixed-grasp lift, the pivot-aware move (Algorithm 1) and the
vertical-object planner (4.1), with the pose-spread check of the nearest and the robust chain.
GraspProblem is what a worker process needs for one candidate; plan_grasp is its entry point.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from runner.config.cell import CellConfig
from runner.config.object import Grasp, ObjectConfig
from runner.config.product_box import at_target, target_words
from runner.config.task import Job, PoseUncertainty
from runner.planning.chain_requests import ChainRequests
from runner.planning.chain_steps import ChainSteps, Steps
from runner.planning.exceptions import PlanningError
from runner.planning.motion_planner import PlannerSettings
from runner.planning.pivot_aware import PivotAwarePlan
from runner.planning.plan_request import PICK_AND_PLACE_CHAIN, PlanRequest
from runner.planning.pose_spread import SpreadMargin
from runner.planning.preplace import preplace_pose
from runner.planning.task_plan import GraspAttempt, RequestResult
from runner.robot import Robot
from runner.world import Clearance

TAIL_SALT = 100  # seed offset of a re-planned R4-R5 tail


@dataclass(frozen=True)
class GraspProblem:
    """Everything one grasp candidate needs, picklable for a worker process (base-frame poses)."""

    job: Job
    product: ObjectConfig
    grasp: Grasp
    cell: CellConfig
    obstacles: tuple  # Box, ... : fixtures, stock, products placed by earlier jobs
    T_base_object: np.ndarray  # rough pick pose of the product
    T_base_place: np.ndarray  # place pose of the object frame
    settings: PlannerSettings
    attempts: int
    lift_height: float
    preplace_offset: float
    preplace_rise: float
    clearance: Clearance
    pivot_aware: PivotAwarePlan  # Algorithm 1, from the pivot-aware skill
    spread: PoseUncertainty = PoseUncertainty()  # true pose's spread approach and lift hold up to
    requests: tuple[PlanRequest, ...] = PICK_AND_PLACE_CHAIN  # the pipeline's chain
    start: tuple[float, ...] | None = None  # arm configuration R1 starts from [rad]; None: home


class GraspChain:
    """Plans the chain of requests (4.5) for one grasp candidate."""

    def __init__(self, problem: GraspProblem, robot: Robot) -> None:
        self.p = problem
        self.robot = robot
        self.T_object_grasp = problem.grasp.pose.matrix()
        self.requests = ChainRequests(problem, robot)
        self.spread = self.requests.spread

    def targets(self) -> dict[str, np.ndarray]:
        """Goal poses of (4.5) by goal: gripper poses up to the lift, object poses after it."""
        T_grasp = self.p.T_base_object @ self.T_object_grasp
        T_lift = T_grasp.copy()
        T_lift[2, 3] += self.p.lift_height
        T_pre = preplace_pose(self.p.T_base_place, self.p.preplace_offset, self.p.preplace_rise)
        return {
            "pregrasp": self.p.T_base_object @ self.p.grasp.pregrasp.pose.matrix(),
            "grasp": T_grasp,
            "lift": T_lift,
            "preplace": T_pre,
            "place": self.p.T_base_place,
        }

    def goal_words(self, goal: str) -> str:
        """What a request to `goal` moves to, as a person names it."""
        product, target = self.p.product.name, target_words(self.p.job.place)
        return {
            "pregrasp": f"the pre-grasp {self.p.grasp.name!r} of the {product} at its pick pose",
            "grasp": f"the grasp {self.p.grasp.name!r} of the {product} at its pick pose",
            "lift": f"the lift of the {product} off its pick pose",
            "preplace": f"the pre-place in front of {target}",
            "place": f"the place of the {product} {at_target(self.p.job.place)}",
        }[goal]

    def spread_margin(self, requests: list[RequestResult]) -> SpreadMargin | None:
        """The margin over the pose spread from the planned pre-grasp configuration (none
        without a request to the pre-grasp; the check measures each configuration once)."""
        pregrasps = [d for r, d in zip(self.p.requests, requests) if r.goal == "pregrasp"]
        if not pregrasps:
            return None
        q_pregrasp = pregrasps[0].segments[-1].q_end
        return self.spread.margin(
            self.robot.full_q(q_pregrasp, 0.0, self.requests.approach_opening)
        )

    def run(self) -> GraspAttempt:
        """The chain (4.5), holding up over the pose spread when the nearest configuration does not.

        The chain is planned from the nearest pre-grasp configuration first; when its approach or
        lift lacks the joint margin over the spread, it is planned again with R1-R3's goals pushed
        off the joint limits (the IK's limit task) and R1 to a pre-grasp configuration that passes
        the spread check (often another branch of the arm's self-motion), and
        that chain is kept unless it needs more in-hand pivots (the riskier modality).
        The nearest chain pauses at its pre-grasp: when that already lacks the margin and the
        robust chain plans without a pivot, the robust chain is kept whatever the nearest one's
        rest, so the rest is never planned (the same choice, without its searches).
        """
        spread_checked = any(r.spread_check for r in self.p.requests)
        nearest_steps = ChainSteps(self.chain_steps())
        robust = None
        if spread_checked and self.pregrasp_short(nearest_steps):
            robust = self.robust_chain()
            if robust.feasible and robust.pivots == 0:
                return robust
        nearest = nearest_steps.finish()
        if nearest.holds(self.spread.required) or not spread_checked:
            return nearest
        robust = self.robust_chain() if robust is None else robust
        if robust.feasible and (not nearest.feasible or robust.pivots <= nearest.pivots):
            return robust
        return nearest

    def pregrasp_short(self, steps: ChainSteps) -> bool:
        """Plan `steps` up to the pre-grasp: whether it lacks the margin over the spread (False
        when the chain ends before, has no pre-grasp or may re-plan it after a later failure)."""
        index = next((i for i, r in enumerate(self.p.requests) if r.goal == "pregrasp"), None)
        if index is None or (
            index + 1 < len(self.p.requests) and self.p.requests[index + 1].replan_previous
        ):
            return False
        done = steps.until(index + 1)
        margin = None if done is None else self.spread_margin(done)
        return margin is not None and margin.margin < self.spread.required

    def robust_chain(self) -> GraspAttempt:
        """The chain with R1-R3's goals off the joint limits, R1's spread-checked."""
        self.requests.robust = True
        try:
            return self.chain()
        finally:
            self.requests.robust = False

    def chain(self) -> GraspAttempt:
        """The chain (4.5) once, all of it."""
        return ChainSteps(self.chain_steps()).finish()

    def chain_steps(self) -> Steps:
        """The chain (4.5) once, a request per step; stops at the first failing request and says why.

        R4's relative angle at the pre-place decides whether R5 can follow; when a request that
        `replan_previous` (R5) fails after the one before succeeded, both are planned again with
        fresh seeds (up to `attempts` times) before the grasp is given up. The attempt's planning
        time leaves out the pauses between steps.
        """
        spent, resumed = 0.0, time.perf_counter()
        start = self.p.cell.robot.home if self.p.start is None else self.p.start
        states = [(np.asarray(start, float), 0.0)]  # (q, theta) before each request
        done: list[RequestResult] = []
        targets, salt, tail_retries = self.targets(), 0, self.p.attempts - 1
        requests = self.p.requests
        while len(done) < len(requests):
            r, (q, theta) = requests[len(done)], states[-1]
            request_start = time.perf_counter()
            try:
                result = self.requests.request(r, q, theta, targets[r.goal], len(done) + salt)
            except PlanningError as error:
                if r.replan_previous and done and tail_retries > 0:
                    tail_retries, salt = tail_retries - 1, salt + TAIL_SALT
                    done.pop()
                    states.pop()
                    continue
                return GraspAttempt(
                    self.p.grasp.name,
                    tuple(done),
                    r.name,
                    error.reason,
                    f"{self.goal_words(r.goal)}: {error}",
                    spent + time.perf_counter() - resumed,
                    self.T_object_grasp,
                )
            done.append(
                RequestResult(
                    r.name,
                    result.segments,
                    result.branch,
                    time.perf_counter() - request_start,
                    r.motion,
                    r.goal,
                )
            )
            states.append((result.segments[-1].q_end, result.segments[-1].pivot_end))
            spent += time.perf_counter() - resumed
            yield done
            resumed = time.perf_counter()
        return GraspAttempt(
            self.p.grasp.name,
            tuple(done),
            None,
            None,
            "",
            spent + time.perf_counter() - resumed,
            self.T_object_grasp,
            self.spread_margin(done),
        )


def plan_grasp(problem: GraspProblem) -> GraspAttempt:
    """Worker entry point: load the robot, plan one grasp candidate."""
    return GraspChain(problem, Robot.from_cell(problem.cell)).run()
