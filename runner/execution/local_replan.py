"""The local re-plan after the visual servo's correction (issue 12): what the correction moved.

The servo (4.3.1) leaves the arm at the pre-grasp of the product's *corrected* pose; the approach
(4.8) and the lift are interpolated from there, and the reconnection (4.9) then converges onto
the planned R4. Planned at the rough pose, those can fail at the corrected one (a joint pushed
over its limit half-way up the lift). Before anything moves, the re-plan predicts the approach
and the lift exactly as the execution will run them (the same interpolator from the commanded
configuration, steered by the same hints) and checks them against the joint limits and the
job's collision worlds, then checks the reconnection's path onto R4.

When the plan does not hold, the arm's redundancy is used: the grasp and lift hints are solved
again with the IK's limit task (runner.planning.ik.MARGIN_IK) from the servoed configuration
and, failing that, from other configurations of the arm at the same pre-grasp pose (another
branch of its self-motion), reached by a short planned move that keeps the camera's pose. A
reconnection that would not hold gets a planned bridge from the corrected lift configuration
onto the start of R4, so R4 and R5 stay as planned. Poses are in the robot base frame.
"""

from __future__ import annotations

import dataclasses
import time
from typing import NamedTuple

import numpy as np

from runner.config.object import Grasp
from runner.execution.joint_reference import CommandState, PlannedPath
from runner.execution.reconnection import ExponentialReconnection
from runner.execution.timed_cartesian_move import InterpolationError, JointMove, interpolated_move
from runner.planning.exceptions import PlanningError
from runner.planning.ik import MARGIN_IK, ik_solutions, joint_margin, solve_ik
from runner.planning.manipulator_planner import ManipulatorPlanner
from runner.planning.motion_planner import PlannerSettings
from runner.planning.segment import SLIPPING_AVOIDANCE, Segment, constant_segment
from runner.planning.task_plan import GraspAttempt, RequestResult
from runner.robot import Robot
from runner.world import World

CHECK_STEP = 0.02  # the reconnection's path is checked every [s]
BRANCHES = 6  # other arm configurations at the servoed pre-grasp pose tried at most [-]
NOT_FOUND = -np.inf  # the margin of a continuation that does not hold [rad]


class Speeds(NamedTuple):
    """(speed [m/s], angular speed [rad/s]) of the approach and of the lift, and α [1/s] of (4.9)."""

    approach: tuple[float, float] = (0.05, 0.5)
    lift: tuple[float, float] = (0.05, 0.5)
    alpha: float = 3.0


@dataclasses.dataclass(frozen=True, eq=False)
class CorrectedJob:
    """What the re-plan needs of one job: the robot, its collision worlds ('free', 'holding'),
    the grasp and the finger openings [m] of the approach and of the hold, the lift height [m],
    the moves' speeds, the joint margin [rad] a continuation should keep, and the planner's
    settings (seeded) for the short planned moves."""

    robot: Robot
    worlds: dict[str, World]
    grasp: Grasp
    approach_opening: float
    held_opening: float
    lift_height: float
    speeds: Speeds
    required: float
    settings: PlannerSettings

    def planner(self, world: str) -> ManipulatorPlanner:
        """A seeded planner in world `world`."""
        rng = np.random.default_rng(self.settings.seed)
        return ManipulatorPlanner(self.robot, self.worlds[world], self.settings, rng=rng)


class Continuation(NamedTuple):
    """The rest of the job after the servo: the chain to follow (R2, R3 hints and R4), a move
    at the servoed pre-grasp pose onto another configuration to play first (None: none), the
    smallest joint margin of the predicted approach and lift [rad], what changed, and the
    re-plan's time [s]."""

    plan: GraspAttempt
    repose: Segment | None
    margin: float
    changed: tuple[str, ...]
    planning_time: float

    @property
    def holds(self) -> bool:
        """A continuation was found (its margin is finite)."""
        return bool(np.isfinite(self.margin))

    def summary(self) -> dict:
        """JSON-ready."""
        return {
            "holds": self.holds,
            "margin": float(self.margin) if self.holds else None,
            "changed": list(self.changed),
            "planning_time": self.planning_time,
        }


class Prediction(NamedTuple):
    """The approach and the lift as the execution will run them (steered by the ends of the
    `steering` moves, which become the chain's R2 and R3)."""

    approach: JointMove
    lift: JointMove
    steering: tuple[JointMove, JointMove]


def grasp_target(robot: Robot, q: np.ndarray, grasp: Grasp) -> np.ndarray:
    """T_base_grasp from the pre-grasp reached at q (n,): T_g^b = T_v^b (T_v^j)^-1 T_g^j (4.8)."""
    T_pregrasp = robot.T_world_grasp(q)
    return T_pregrasp @ np.linalg.inv(grasp.pregrasp.pose.matrix()) @ grasp.pose.matrix()


def lift_target(robot: Robot, q: np.ndarray, lift_height: float) -> np.ndarray:
    """T_base_lift: the grasp frame at q (n,) raised by lift_height [m] (4.5)."""
    T_lift = robot.T_world_grasp(q)
    T_lift[2, 3] += lift_height
    return T_lift


def moves(
    job: CorrectedJob, q: np.ndarray, hints: tuple[np.ndarray, np.ndarray]
) -> tuple[JointMove, JointMove] | None:
    """The approach from q (n,) and the lift after it, as the stages run them steered by hints
    (the planned R2 and R3 ends); None when the IK is lost on the way."""
    robot, (v, w), (v_l, w_l) = job.robot, job.speeds.approach, job.speeds.lift
    try:
        approach = interpolated_move(robot, q, grasp_target(robot, q, job.grasp), v, w, hints[0])
        T_lift = lift_target(robot, approach.q[-1], job.lift_height)
        lift = interpolated_move(robot, approach.q[-1], T_lift, v_l, w_l, hints[1])
    except InterpolationError:
        return None
    return approach, lift


def predict(
    job: CorrectedJob, q: np.ndarray, hints: tuple[np.ndarray, np.ndarray]
) -> Prediction | None:
    """What the execution runs from q once the chain's R2 and R3 end where the moves steered by
    `hints` end: those moves are the steering, the moves steered by their ends the prediction."""
    steering = moves(job, q, hints)
    if steering is None:
        return None
    executed = moves(job, q, (steering[0].q[-1], steering[1].q[-1]))
    return None if executed is None else Prediction(*executed, steering)


def collision_free(world: World, robot: Robot, qs: np.ndarray, opening: float) -> bool:
    """No arm configuration of qs (m, n) collides in `world` with the fingers `opening` [m]."""
    return not any(world.in_collision(robot.full_q(q, 0.0, opening)) for q in qs)


def prediction_margin(job: CorrectedJob, prediction: Prediction) -> float:
    """Smallest joint margin [rad] of a collision-free prediction; NOT_FOUND when it collides."""
    robot = job.robot
    if not collision_free(job.worlds["free"], robot, prediction.approach.q, job.approach_opening):
        return NOT_FOUND
    if not collision_free(job.worlds["holding"], robot, prediction.lift.q, job.held_opening):
        return NOT_FOUND
    path = np.vstack([prediction.approach.q, prediction.lift.q])
    return min(joint_margin(q, robot.lower, robot.upper).margin for q in path)


def reconnection_holds(job: CorrectedJob, q_lift: np.ndarray, request: RequestResult) -> bool:
    """(4.9) from standing at q_lift (n,) onto R4 stays inside the limits and collision-free."""
    path = PlannedPath(request.segments)
    connection = ExponentialReconnection(
        CommandState.at_rest(q_lift), path(0.0).state, job.speeds.alpha
    )
    robot = job.robot
    for tau in np.arange(0.0, path.duration + CHECK_STEP, CHECK_STEP):
        q = connection(path(min(tau, path.duration)).state, tau).q
        if np.any(q < robot.lower) or np.any(q > robot.upper):
            return False
        if job.worlds["holding"].in_collision(robot.full_q(q, 0.0, job.held_opening)):
            return False
    return True


def margin_hints(job: CorrectedJob, q: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
    """Grasp and lift configurations (n,) solved from q with the IK's limit task; None if none."""
    robot, arm = job.robot, job.robot.index.arm
    T_grasp = grasp_target(robot, q, job.grasp)
    at_grasp = solve_ik(robot, robot.grasp_frame, T_grasp, robot.full_q(q), arm, MARGIN_IK)
    if at_grasp is None:
        return None
    T_lift = lift_target(robot, at_grasp[arm], job.lift_height)
    at_lift = solve_ik(robot, robot.grasp_frame, T_lift, at_grasp, arm, MARGIN_IK)
    return None if at_lift is None else (at_grasp[arm], at_lift[arm])


def best_from(
    job: CorrectedJob, q: np.ndarray, planned: tuple[np.ndarray, np.ndarray]
) -> tuple[Prediction | None, float]:
    """From q: the prediction steered by the planned hints, else by margin hints; with its margin."""
    best: tuple[Prediction | None, float] = (None, NOT_FOUND)
    for hints in (planned, margin_hints(job, q)):
        prediction = None if hints is None else predict(job, q, hints)
        margin = NOT_FOUND if prediction is None else prediction_margin(job, prediction)
        if margin > best[1]:
            best = (prediction, margin)
        if margin >= job.required:
            break
    return best


def segment_of(move: JointMove, kind: str) -> Segment:
    """An interpolated move as a planned segment (pivot 0, slipping avoidance)."""
    return constant_segment(kind, move.t, move.q, np.zeros(len(move.t)), SLIPPING_AVOIDANCE, 0.0)


def planned_move(
    job: CorrectedJob, world: str, q0: np.ndarray, q_goal: np.ndarray, kind: str
) -> Segment | None:
    """A planned arm move (n,) -> (n,) in `world` with that world's finger opening; None if none."""
    opening = job.approach_opening if world == "free" else job.held_opening
    start, goal = job.robot.full_q(q0, 0.0, opening), job.robot.full_q(q_goal, 0.0, opening)
    try:
        return job.planner(world).plan_to_configuration(start, goal, kind).segment
    except PlanningError:
        return None


def branches(job: CorrectedJob, q: np.ndarray) -> list[np.ndarray]:
    """Other arm configurations (n,) with the grasp frame where it is at q, nearest first."""
    robot, arm = job.robot, job.robot.index.arm
    settings = dataclasses.replace(MARGIN_IK, solutions=BRANCHES + 1)
    rng = np.random.default_rng(job.settings.seed)
    T = robot.T_world_grasp(q)
    found = ik_solutions(robot, robot.grasp_frame, T, robot.full_q(q), arm, rng, settings)
    return [f[arm] for f in found if np.linalg.norm(f[arm] - q) > settings.min_distance]


def onto_r4(
    job: CorrectedJob, q_lift: np.ndarray, request: RequestResult
) -> tuple[RequestResult, bool] | None:
    """R4 as planned when (4.9) holds from q_lift (n,), else with a planned bridge onto its start
    in front (True: bridged); None when neither holds."""
    if reconnection_holds(job, q_lift, request):
        return request, False
    bridge = planned_move(job, "holding", q_lift, request.segments[0].q[0], "R4_bridge")
    if bridge is None:
        return None
    return dataclasses.replace(request, segments=(bridge, *request.segments)), True


def chain_after(
    plan: GraspAttempt, prediction: Prediction, r4: RequestResult, planning_time: float
) -> GraspAttempt:
    """The chain with R2 and R3 steered by the prediction and R4 as given (R1, R5 as planned)."""
    steered = {
        "R2": RequestResult("R2", (segment_of(prediction.steering[0], "R2"),), "after_servo", 0.0),
        "R3": RequestResult("R3", (segment_of(prediction.steering[1], "R3"),), "after_servo", 0.0),
        "R4": r4,
    }
    requests = tuple(steered.get(r.name, r) for r in plan.requests)
    return dataclasses.replace(
        plan, requests=requests, planning_time=plan.planning_time + planning_time
    )


def kept(job: CorrectedJob, plan: GraspAttempt, q: np.ndarray) -> bool:
    """The plan holds from q (n,) as it is: approach, lift with the margin, and (4.9) onto R4."""
    ends = tuple(plan_request(plan, name).segments[-1].q_end for name in ("R2", "R3"))
    predicted = moves(job, q, ends)
    if predicted is None:
        return False
    margin = prediction_margin(job, Prediction(*predicted, predicted))
    return margin >= job.required and reconnection_holds(
        job, predicted[1].q[-1], plan_request(plan, "R4")
    )


def plan_request(plan: GraspAttempt, name: str) -> RequestResult:
    """Request `name` of a chain."""
    return next(r for r in plan.requests if r.name == name)


def continuation(job: CorrectedJob, plan: GraspAttempt, q: np.ndarray) -> Continuation:
    """The rest of the chain from the servoed configuration q (n,): as planned when it holds;
    else the first re-planned approach, lift and R4 keeping the margin (from q, then from other
    configurations at the same pose), or the one with the most margin; margin NOT_FOUND: none."""
    started = time.perf_counter()
    if kept(job, plan, q):
        return Continuation(plan, None, job.required, (), time.perf_counter() - started)
    planned = tuple(plan_request(plan, name).segments[-1].q_end for name in ("R2", "R3"))
    best = Continuation(plan, None, NOT_FOUND, (), 0.0)
    for start in (q, *branches(job, q)):
        repose = None if start is q else planned_move(job, "free", q, start, "repose")
        if start is not q and repose is None:
            continue
        prediction, margin = best_from(job, start, planned)
        r4 = (
            None
            if prediction is None
            else onto_r4(job, prediction.lift.q[-1], plan_request(plan, "R4"))
        )
        if r4 is None or margin <= best.margin:
            continue
        changed = ("R2", "R3") + (("R4",) if r4[1] else ()) + (("repose",) if repose else ())
        elapsed = time.perf_counter() - started
        best = Continuation(
            chain_after(plan, prediction, r4[0], elapsed), repose, margin, changed, elapsed
        )
        if margin >= job.required:
            break
    return best._replace(planning_time=time.perf_counter() - started)
