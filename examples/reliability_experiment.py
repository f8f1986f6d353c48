"""Reliability experiment of section 4.1.1 (table 4.1): slow and fast tool motions with the product held.

    .venv/bin/python examples/reliability_experiment.py --out DIR

The thesis held object E, commanded "simple motions along and about the three axes of the tool
frame" (six slow, six fast) with the modality switch active, and measured the object-to-finger
angle before and after each: mean 0.104 / 0.112 rad, max 0.181 / 0.194 rad (slow / fast).

Here P_B is picked from the tray by the public pipeline (examples/tasks/reliability/); the plan's
R1-R3 come from plan_task, and its R4, which the pipeline plays through the reconnection (4.9), is
replaced by the experiment's motion program: an OMPL-planned fixed-grasp transfer to a hold pose in
front of the robot (at the tray the arm is too near its limits for the motions), then per tool axis
a translation start → +a → −a → start (a = 5 cm) and a rotation likewise (a = 0.3 rad), slow and fast. The 4.1 modality switch marks pivoting wherever the hanging angle of the object (the
virtual joint) changes, which is only the rotation about the grasp axis z. The angle deviation is
the plant's true in-hand angle after the motion minus before it (what the inclinometer measured).
Writes DIR/metrics.json and DIR/reliability.png.
"""

from __future__ import annotations

import dataclasses
import sys
from pathlib import Path
from typing import NamedTuple

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from experiment_run import ExampleRun, PlantProbe, command_line, execute, load, write_metrics  # noqa: E402

from runner.execution.timed_cartesian_move import InterpolationError, interpolated_move  # noqa: E402
from runner.planning.cell_scene import (
    fixture_boxes,  # noqa: E402
    held_object,  # noqa: E402
)
from runner.planning.ik import ik_solutions  # noqa: E402
from runner.planning.manipulator_planner import ManipulatorPlanner, Model  # noqa: E402
from runner.planning.motion_planner import PlannerSettings  # noqa: E402
from runner.planning.segment import SLIPPING_AVOIDANCE, Segment, constant_segment  # noqa: E402
from runner.planning.task_plan import RequestResult, TaskPlan  # noqa: E402
from runner.planning.task_planner import plan_task  # noqa: E402
from runner.planning.vertical_object_planner import modality_switches  # noqa: E402
from runner.robot import PIVOT_SPEED, Robot, hanging_angle  # noqa: E402
from runner.world import HeldObject, World  # noqa: E402

TASK = "reliability/hold_p_b.yaml"
TABLE_4_1 = {"slow": {"mean": 0.104, "max": 0.181}, "fast": {"mean": 0.112, "max": 0.194}}  # [rad]
AMPLITUDE = {"translation": 0.05, "rotation": 0.3}  # [m], [rad]
# Peak tool speeds [m/s], [rad/s] of the quintic time law, upper bounds: a leg is slowed further where
# it would exceed the arm's joint limits (`stretch`). Fast turns at the planner's pivot speed limit
# (runner.robot.PIVOT_SPEED), the fastest any plan asks the virtual joint to follow; slow at a quarter.
SPEEDS = {"slow": (0.05, PIVOT_SPEED / 4), "fast": (0.25, PIVOT_SPEED)}
HOLD_POSITION = np.array([0.75, -0.1, 0.4])  # where the motions start, base frame [m]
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


def motion_program(
    planner: ManipulatorPlanner, q_lift: np.ndarray, held: HeldObject, seed: int = 0
) -> list[Segment]:
    """Transfer to a hold configuration, then every motion of MOTIONS as one segment from there.

    The hold configuration: the first IK solution at HOLD_POSITION (oriented as after the lift,
    nearest the lift configuration first) from which all twelve motions interpolate.
    """
    robot = planner.robot
    T_hold = robot.T_world_grasp(q_lift)
    T_hold[:3, 3] = HOLD_POSITION
    arm = robot.index.arm
    for q in ik_solutions(
        robot, robot.grasp_frame, T_hold, robot.full_q(q_lift), arm, np.random.default_rng(seed)
    ):
        try:
            motions = [
                segment(robot, held.com_grasp0, m.name, *motion_legs(robot, q[arm], m))
                for m in MOTIONS
            ]
        except InterpolationError:
            continue
        return [planned_transfer(planner, q_lift, q[arm], held.opening), *motions]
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


def theta_at(series: np.ndarray, t: float) -> float:
    """True in-hand angle [rad] at the last sample at or before t [s]."""
    i = max(int(np.searchsorted(series[:, 0], t + 1e-9)) - 1, 0)
    return float(series[i, 3])


def deviations(run: ExampleRun, segments: list[Segment], start: float) -> dict:
    """Per motion: in-hand angle change over the motion [rad], largest excursion, share of pivoting samples."""
    series = run.backend.series()
    starts = start + np.r_[0.0, np.cumsum([s.duration for s in segments])]
    out = {}
    names = {m.name for m in MOTIONS}
    for s, t0, t1 in zip(segments, starts[:-1], starts[1:]):
        if s.kind not in names:
            continue
        inside = (series[:, 0] >= t0) & (series[:, 0] <= t1)
        theta0 = theta_at(series, t0)
        out[s.kind] = {
            "deviation": abs(theta_at(series, t1) - theta0),
            "max_excursion": float(np.nanmax(np.abs(series[inside, 3] - theta0))),
            "pivoting_share": float(np.mean(s.modality_samples)),
            "duration": s.duration,
        }
    return out


def table(per_motion: dict) -> dict:
    """Mean and max deviation [rad] per speed, as table 4.1, beside the thesis' numbers."""
    rows = {}
    for speed in SPEEDS:
        values = [m["deviation"] for name, m in per_motion.items() if name.endswith(speed)]
        rows[speed] = {
            "mean": float(np.nanmean(values)),
            "max": float(np.nanmax(values)),
            "n": len(values),
            "thesis": TABLE_4_1[speed],
        }
    return rows


def plot(run: ExampleRun, out: Path) -> Path:
    """In-hand angle and grasp force over the run."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    s = run.backend.series()
    fig, (ax1, ax2) = plt.subplots(2, 1, sharex=True, figsize=(9, 5))
    ax1.plot(s[:, 0], s[:, 3])
    ax1.set_ylabel("in-hand angle θ [rad]")
    ax2.plot(s[:, 0], s[:, 4])
    ax2.set_ylabel("grasp force [N]")
    ax2.set_xlabel("t [s]")
    fig.tight_layout()
    fig.savefig(out / "reliability.png", dpi=100)
    plt.close(fig)
    return out / "reliability.png"


def main(out: Path) -> dict:
    """Pick, hold, move; table 4.1 into DIR/metrics.json."""
    loaded = load(TASK)
    plan = plan_task(loaded.task, loaded.products, loaded.cell)
    chosen = plan.jobs[0].chosen
    product = loaded.products[plan.jobs[0].product]
    robot = Robot.from_cell(loaded.cell)
    held = held_object(product, product.grasp(chosen.grasp))
    settings = loaded.task.planner
    planner = ManipulatorPlanner(
        robot,
        World(robot, fixture_boxes(loaded.cell), held),
        PlannerSettings.from_config(settings),
        rng=np.random.default_rng(settings.seed),
    )
    q_lift = next(r for r in chosen.requests if r.name == "R3").segments[-1].q_end
    segments = motion_program(planner, q_lift, held)
    run = execute(loaded, out / "runs", with_motions(plan, segments), wrap=PlantProbe)
    outcome = run.result.outcomes[0]
    stage = next((s for s in outcome.stages if s["name"] == "motions"), None)
    per_motion = (
        deviations(run, segments, stage["start"]) if stage and stage["status"] == "done" else {}
    )
    metrics = {
        "product": product.name,
        "grasp": chosen.grasp,
        "outcome": outcome.status,
        "failure": outcome.failure,
        "message": outcome.message,
        "drops_while_held": run.drops_before(stage["end"]) if stage else run.drops(),
        "motions": per_motion,
        "table_4_1": table(per_motion) if per_motion else None,
        "planning_wall": run.planning_wall,
        "execution_wall": run.execution_wall,
    }
    write_metrics(out, metrics)
    plot(run, out)
    for speed, row in (metrics["table_4_1"] or {}).items():
        print(
            f"{speed}: mean {row['mean']:.3f} rad, max {row['max']:.3f} rad "
            f"(thesis {row['thesis']['mean']} / {row['thesis']['max']})"
        )
    return metrics


if __name__ == "__main__":
    command_line(main, __doc__)
