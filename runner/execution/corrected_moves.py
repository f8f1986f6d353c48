"""The approach and the lift as the execution will run them from the servoed arm (issue 12).

After the visual servo (4.3.1) the approach (4.8) and the lift are interpolated from the
commanded configuration, steered by the planned R2 and R3 ends
(runner.execution.timed_cartesian_move): a deterministic function of its inputs, so the
re-plan (runner.execution.local_replan) predicts them exactly before anything moves and checks
them against the joint limits and the job's collision worlds, and checks the reconnection
(4.9) from the predicted lift onto R4. Poses are in the robot base frame.
"""

from __future__ import annotations

import dataclasses
from typing import NamedTuple

import numpy as np

from runner.config.object import Grasp
from runner.execution.joint_reference import CommandState, PlannedPath
from runner.execution.reconnection import ExponentialReconnection
from runner.execution.timed_cartesian_move import InterpolationError, JointMove, interpolated_move
from runner.planning.ik import MARGIN_IK, joint_margin, solve_ik
from runner.planning.manipulator_planner import ManipulatorPlanner
from runner.planning.motion_planner import PlannerSettings
from runner.planning.task_plan import RequestResult
from runner.robot import Robot
from runner.world import World

CHECK_STEP = 0.02  # the reconnection's path is checked every [s]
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
