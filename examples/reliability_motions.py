"""The motion program of the reliability experiment (4.1.1, table 4.1), planned for the executor.

A fixed-grasp transfer (OMPL, TOPPRA) from the lift to a hold pose in front of the robot (at the
tray the arm is too near its limits for the motions), a rest there (REST), then per tool axis a
translation start -> +a -> -a -> start (a = 5 cm) and a rotation likewise (a = 0.3 rad), each
interpolated (4.8) within the arm's joint limits, and a rest (REST) again at the end. The 4.1 modality switch marks pivoting wherever
the hanging angle of the object (the virtual joint) changes, which is only the rotation about the
grasp axis z.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from typing import NamedTuple

import numpy as np

from runner.execution.timed_cartesian_move import InterpolationError, interpolated_move
from runner.planning.ik import ik_solutions
from runner.planning.manipulator_planner import ManipulatorPlanner, Model
from runner.planning.segment import SLIPPING_AVOIDANCE, Segment, constant_segment
from runner.planning.task_plan import RequestResult, TaskPlan
from runner.planning.vertical_object_planner import modality_switches
from runner.robot import PIVOT_SPEED, Robot, hanging_angle
from runner.world import HeldObject

AMPLITUDE = {"translation": 0.05, "rotation": 0.3}  # [m], [rad]
# Peak tool speeds [m/s], [rad/s] of the quintic time law, upper bounds: a leg is slowed further where
# it would exceed the arm's joint limits (`stretch`). Fast turns at the planner's pivot speed limit
# (runner.robot.PIVOT_SPEED), the fastest any plan asks the virtual joint to follow; slow at a quarter.
SPEEDS = {"slow": (0.05, PIVOT_SPEED / 4), "fast": (0.25, PIVOT_SPEED)}
HOLD_POSITION = np.array([0.75, -0.1, 0.4])  # where the motions start, base frame [m]
# The arm rests this long at the hold pose before the first motion [s]: the thesis measured the
# initial angle with the object put in the still gripper by hand; here the object comes from a
# time-optimal transfer (~0.6 s at the joint limits) and rings in the soft pads for ~0.2 s after
# the arm's servo stops (measured: 0.016 rad of rebound, counted in the first motion before this).
# The program ends with the same rest: its last motion is a gripper pivot, after which the object
# still turned towards its hang at ~0.1 rad/s when the stage ended and the fingers opened
# (measured on seed 0, slow); the thesis read the final angle in a still gripper too.
REST = 1.0
SAMPLE_STEP = 0.02  # [s]


class Motion(NamedTuple):
    """One motion of the program: 'translation' or 'rotation' along/about tool axis 0..2, at a speed."""

    kind: str
    axis: int
    speed: str

    @property
    def name(self) -> str:
        """e.g. 'rotation_z_fast'."""
        return f"{self.kind}_{'xyz'[self.axis]}_{self.speed}"


MOTIONS = tuple(Motion(k, a, s) for s in SPEEDS for k in AMPLITUDE for a in range(3))


def program_of(speed: str) -> tuple[Motion, ...]:
    """The whole motion program at one speed: the six motions along and about the tool axes."""
    return tuple(m for m in MOTIONS if m.speed == speed)


def tool_offset(motion: Motion, amount: float) -> np.ndarray:
    """T_grasp_moved (4, 4): `amount` [m or rad] along / about the grasp frame axis."""
    T = np.eye(4)
    if motion.kind == "translation":
        T[motion.axis, 3] = amount
        return T
    c, s = np.cos(amount), np.sin(amount)
    i, j = [k for k in range(3) if k != motion.axis]
    T[i, i], T[i, j], T[j, i], T[j, j] = c, -s, s, c
    return T


def stretch(robot: Robot, move) -> float:
    """Time-scale factor >= 1 [-] that keeps a move within the arm's joint speed and acceleration limits.

    Slowing the time law by k divides joint speeds by k and accelerations by k^2. A move the arm
    cannot follow is not a fast motion but a tracking error (1.2 rad before this, with the
    rotation about z asking 2.8 times joint 5's acceleration limit), and the 4.1 switch, timed
    on the command, then fires while the real wrist still turns at 1 rad/s; the thesis
    synchronises the switch with the joint state.
    """
    t = np.linspace(0.0, move.duration, 400)
    speed = np.max(np.abs(move.spline(t, 1)) / robot.velocity_limits)
    acceleration = np.max(np.abs(move.spline(t, 2)) / robot.acceleration_limits)
    return max(1.0, float(speed), float(np.sqrt(acceleration)))


def cartesian_legs(
    robot: Robot, q0: np.ndarray, goals: list[np.ndarray], speeds: tuple[float, float]
) -> tuple[np.ndarray, np.ndarray]:
    """Interpolated moves (4.8) through grasp-frame goals, each from rest to rest and within the arm's
    limits (`stretch`): t (m,) [s], q (m, n) [rad]."""
    ts, qs, t0, q = [np.zeros(1)], [q0[None]], 0.0, q0
    for T in goals:
        move = interpolated_move(robot, q, T, *speeds)
        k = stretch(robot, move)
        duration = k * move.duration
        samples = np.array(np.arange(SAMPLE_STEP, duration, SAMPLE_STEP).tolist() + [duration])
        ts.append(t0 + samples)
        qs.append(move.spline(samples / k))
        t0, q = t0 + duration, move.q[-1]
    return np.concatenate(ts), np.vstack(qs)


def segment(
    robot: Robot, com_grasp0: np.ndarray, kind: str, t: np.ndarray, q: np.ndarray
) -> Segment:
    """A segment whose virtual joint is the object's hanging angle, with the 4.1 per-sample modality."""
    hanging = np.unwrap([hanging_angle(robot.T_world_grasp(qi)[:3, :3], com_grasp0) for qi in q])
    pivot = hanging - hanging[0]
    modes, _ = modality_switches(t, pivot)
    return Segment(kind, t, q, pivot, int(modes.max(initial=0)), modes, 0.0)


def motion_legs(robot: Robot, q_hold: np.ndarray, motion: Motion) -> tuple[np.ndarray, np.ndarray]:
    """start → +a → −a → start along / about one tool axis: t (m,) [s], q (m, n) [rad]."""
    T_hold = robot.T_world_grasp(q_hold)
    a = AMPLITUDE[motion.kind]
    return cartesian_legs(
        robot, q_hold, [T_hold @ tool_offset(motion, x) for x in (a, -a, 0.0)], SPEEDS[motion.speed]
    )


def planned_transfer(
    planner: ManipulatorPlanner, q_lift: np.ndarray, q_hold: np.ndarray, opening: float
) -> Segment:
    """A collision-free, TOPPRA-timed fixed-grasp move q_lift → q_hold (n,) [rad] through OMPL, as R3 is planned."""
    robot = planner.robot
    q0 = robot.full_q(q_lift, 0.0, opening)
    arm = robot.index.arm
    path = planner.plan_path(
        q0, [robot.full_q(q_hold, 0.0, opening)], planner.active(Model.STANDARD), ()
    )
    timing = planner.timed(path, planner.validity(q0, arm, ()))
    return constant_segment(
        "transfer", timing.t, timing.q, np.zeros(len(timing.t)), SLIPPING_AVOIDANCE, 0.0
    )


def rest_at(q: np.ndarray, kind: str = "rest") -> Segment:
    """The arm still at q (n,) [rad] for REST [s], in slipping avoidance."""
    t = np.arange(0.0, REST + SAMPLE_STEP / 2, SAMPLE_STEP)
    q = np.repeat(np.asarray(q)[None], len(t), axis=0)
    return constant_segment(kind, t, q, np.zeros(len(t)), SLIPPING_AVOIDANCE, 0.0)


def motion_program(
    planner: ManipulatorPlanner,
    q_lift: np.ndarray,
    held: HeldObject,
    motions: Sequence[Motion] = MOTIONS,
    seed: int = 0,
) -> list[Segment]:
    """Transfer to a hold configuration, rest there (REST), then every one of `motions` as one
    segment from there, then rest again (REST).

    The hold configuration: the first IK solution at HOLD_POSITION (oriented as after the lift,
    nearest the lift configuration first) from which all the motions interpolate.
    """
    robot = planner.robot
    T_hold = robot.T_world_grasp(q_lift)
    T_hold[:3, 3] = HOLD_POSITION
    arm = robot.index.arm
    for q in ik_solutions(
        robot, robot.grasp_frame, T_hold, robot.full_q(q_lift), arm, np.random.default_rng(seed)
    ):
        try:
            legs = [
                segment(robot, held.com_grasp0, m.name, *motion_legs(robot, q[arm], m))
                for m in motions
            ]
        except InterpolationError:
            continue
        transfer = planned_transfer(planner, q_lift, q[arm], held.opening)
        rests = rest_at(transfer.q[-1]), rest_at(legs[-1].q[-1], "final_rest")
        return [transfer, rests[0], *legs, rests[1]]
    raise InterpolationError(0.0, T_hold)


def with_motions(plan: TaskPlan, segments: list[Segment]) -> TaskPlan:
    """The plan with its R4 replaced by the motion program."""
    job = plan.jobs[0]
    chosen = job.chosen
    requests = tuple(
        RequestResult("R4", tuple(segments), "reliability_motions", 0.0) if r.name == "R4" else r
        for r in chosen.requests
    )
    attempt = dataclasses.replace(chosen, requests=requests)
    attempts = tuple(attempt if a.grasp == chosen.grasp else a for a in job.attempts)
    return dataclasses.replace(plan, jobs=(dataclasses.replace(job, attempts=attempts),))
