"""The local re-plan after the visual servo's correction (issue 12): what the correction moved.

Planned at the rough pose, the approach, the lift and the reconnection onto R4 can fail at the
corrected one (a joint pushed over its limit half-way up the lift). The re-plan predicts them
as the execution will run them (runner.execution.corrected_moves) and keeps the plan when they
hold with the joint margin. Else it uses the arm's redundancy: the grasp and lift hints solved
again with the IK's limit task (runner.planning.ik.MARGIN_IK) from the servoed configuration
and, failing that, from other configurations of the arm at the same pre-grasp pose (another
branch of its self-motion; the camera keeps its pose), reached by a short planned move. A
reconnection that would not hold gets a planned bridge from the corrected lift configuration
onto the start of R4, so R4 and R5 stay as planned. Nothing of the whole job is planned again.
"""

from __future__ import annotations

import dataclasses
import time
from typing import NamedTuple

import numpy as np

from runner.execution.corrected_moves import (
    NOT_FOUND,
    CorrectedJob,
    Prediction,
    best_from,
    moves,
    prediction_margin,
    reconnection_holds,
)
from runner.execution.timed_cartesian_move import JointMove
from runner.planning.exceptions import PlanningError
from runner.planning.ik import MARGIN_IK, ik_solutions
from runner.planning.segment import SLIPPING_AVOIDANCE, Segment, constant_segment
from runner.planning.task_plan import GraspAttempt, RequestResult

BRANCHES = 6  # other arm configurations at the servoed pre-grasp pose tried at most [-]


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


def chain_after(plan: GraspAttempt, prediction: Prediction, r4: RequestResult) -> GraspAttempt:
    """The chain with R2 and R3 steered by the prediction and R4 as given (R1, R5 as planned)."""
    steered = {
        name: dataclasses.replace(
            plan_request(plan, name),
            segments=(segment_of(steering, name),),
            branch="after_servo",
            planning_time=0.0,
        )
        for name, steering in zip(("R2", "R3"), prediction.steering, strict=True)
    }
    steered["R4"] = r4
    return dataclasses.replace(plan, requests=tuple(steered.get(r.name, r) for r in plan.requests))


def kept_margin(job: CorrectedJob, plan: GraspAttempt, q: np.ndarray) -> float:
    """The plan's margin [rad] from q (n,) as it is: approach, lift, and (4.9) onto R4 holding
    (NOT_FOUND when one does not)."""
    ends = tuple(plan_request(plan, name).segments[-1].q_end for name in ("R2", "R3"))
    predicted = moves(job, q, ends)
    if predicted is None:
        return NOT_FOUND
    margin = prediction_margin(job, Prediction(*predicted, predicted))
    holds = reconnection_holds(job, predicted[1].q[-1], plan_request(plan, "R4"))
    return margin if holds else NOT_FOUND


def plan_request(plan: GraspAttempt, name: str) -> RequestResult:
    """Request `name` of a chain."""
    return next(r for r in plan.requests if r.name == name)


def from_start(
    job: CorrectedJob, plan: GraspAttempt, q: np.ndarray, start: np.ndarray, floor: float
) -> Continuation | None:
    """The continuation from `start` (q (n,) itself, or another configuration at its pose reached
    by a planned repose) if its margin beats `floor` [rad] and R4 follows; else None."""
    planned = tuple(plan_request(plan, name).segments[-1].q_end for name in ("R2", "R3"))
    prediction, margin = best_from(job, start, planned)
    if prediction is None or margin <= floor:
        return None
    r4 = onto_r4(job, prediction.lift.q[-1], plan_request(plan, "R4"))
    repose = None if start is q else planned_move(job, "free", q, start, "repose")
    if r4 is None or (start is not q and repose is None):
        return None
    changed = ("R2", "R3") + (("R4",) if r4[1] else ()) + (("repose",) if repose else ())
    return Continuation(chain_after(plan, prediction, r4[0]), repose, margin, changed, 0.0)


def continuation(job: CorrectedJob, plan: GraspAttempt, q: np.ndarray) -> Continuation:
    """The rest of the chain from the servoed configuration q (n,): as planned when it holds;
    else the first re-planned approach, lift and R4 keeping the margin (from q, then from other
    configurations at the same pose), or the one with the most margin (the plan as it is when
    none beats it); margin NOT_FOUND: nothing holds."""
    started = time.perf_counter()
    margin = kept_margin(job, plan, q)
    best = Continuation(plan, None, margin, (), 0.0)
    if margin < job.required:  # the plan as it is stays the floor a re-plan must beat
        for start in (q, *branches(job, q)):
            best = from_start(job, plan, q, start, best.margin) or best
            if best.margin >= job.required:
                break
    elapsed = time.perf_counter() - started
    if best.changed:
        best = best._replace(plan=_timed(best.plan, elapsed))
    return best._replace(planning_time=elapsed)


def _timed(plan: GraspAttempt, elapsed: float) -> GraspAttempt:
    """The chain with the re-plan's time [s] added to its planning time."""
    return dataclasses.replace(plan, planning_time=plan.planning_time + elapsed)
