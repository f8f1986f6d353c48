"""Reliability experiment of section 4.1.1 (table 4.1) with the thesis' protocol.

    .venv/bin/python examples/reliability_experiment.py --out DIR [--seed S] [--repetitions N]

The thesis placed object E in the gripper by hand at an initial angle between object and fingers
of -0.028 ... 0.060 rad (inclinometer), commanded "simple motions along and about the three axes
of the tool frame" with the modality switch active, measured the angle again afterwards, and did
so six times slowly and six times fast: mean 0.104 / 0.112 rad, max 0.181 / 0.194 rad.

Here each repetition is one run of the public pipeline (examples/tasks/reliability/): P_B is
picked from the tray with its grasps turned about the grasp axis by the repetition's initial
angle (drawn uniformly in that range from `--seed`), so the product sits in the fingers at that
angle, its centre of mass off the hanging line; the plan's R4 is replaced by the whole motion
program at one speed (examples/reliability_motions.py: a transfer to a hold pose, a rest,
the six motions, a rest). The deviation of a repetition is the plant's true in-hand angle after
the final rest minus at the start of the first motion, both with the arm at rest at the hold
pose for REST [s] (what the inclinometer measured where the thesis had put the object in by
hand, in a still gripper; `deviation_before_rest` reads the end before the final rest, where the
object may still be turning after the last gripper pivot); `with_transfer` counts from the lift
instead. Beside it, the angles at the start and the end and the true hanging angle
(examples/reliability_hang.py): the program ends with a gripper pivot, which leaves the object
at its hang, so |hang - start| is a floor no controller that lets it hang goes under
(`hang_floor`). The rotation's `last_leg_lead_*` say how far the object ran ahead of the planned
in-hand angle (start + virtual joint) in its last leg, the only place a grasp force can brake: it
ends the leg behind, on the hang side, so tracking the plan with a brake cannot return it to the
start. Every repetition runs on its own sensor-noise seed. Writes DIR/metrics.json and
DIR/reliability.png (the first repetition).
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation

sys.path.insert(0, str(Path(__file__).resolve().parent))
from experiment_run import (  # noqa: E402
    ExampleRun,
    PlantProbe,
    calibrated_torque_scale,
    execute,
    load,
    write_metrics,
)
from reliability_hang import hang_readings, true_hang_angle  # noqa: E402
from reliability_motions import (  # noqa: E402
    MOTIONS,
    REST,
    SPEEDS,
    motion_program,
    program_of,
    with_motions,
)

from runner.config import LoadedTask  # noqa: E402
from runner.config.object import ObjectConfig  # noqa: E402
from runner.config.types import Pose  # noqa: E402
from runner.planning.cell_scene import fixture_boxes, held_object  # noqa: E402
from runner.planning.manipulator_planner import ManipulatorPlanner  # noqa: E402
from runner.planning.motion_planner import PlannerSettings  # noqa: E402
from runner.planning.segment import Segment  # noqa: E402
from runner.planning.task_planner import plan_task  # noqa: E402
from runner.robot import Robot  # noqa: E402
from runner.world import World  # noqa: E402

TASK = "reliability/hold_p_b.yaml"
TABLE_4_1 = {"slow": {"mean": 0.104, "max": 0.181}, "fast": {"mean": 0.112, "max": 0.194}}  # [rad]
REPETITIONS = 6  # per speed, as the thesis
INITIAL_ANGLES = (-0.028, 0.060)  # the thesis' measured initial object-to-finger angles [rad]


def pose_of(T: np.ndarray) -> Pose:
    """The config Pose of a homogeneous transform (4, 4)."""
    quat = Rotation.from_matrix(T[:3, :3]).as_quat(scalar_first=True)
    return Pose(xyz=T[:3, 3].tolist(), quat=quat.tolist())


def turned_grasps(product: ObjectConfig, theta0: float) -> ObjectConfig:
    """The product with every grasp (and its pre-grasp with it) turned about the grasp axis z so
    that the object sits at theta0 [rad] in the fingers: T_grasp_object = Rz(theta0) T_grasp_object."""
    grasps = []
    for grasp in product.grasps:
        T_object_grasp = grasp.pose.matrix()
        turn = np.eye(4)
        turn[:3, :3] = Rotation.from_rotvec([0.0, 0.0, -theta0]).as_matrix()
        T_object_turned = T_object_grasp @ turn  # the fingers' new frame, object frame
        T_turned_grasp = T_object_turned @ np.linalg.inv(T_object_grasp)
        pregrasp = grasp.pregrasp.model_copy(
            update={"pose": pose_of(T_turned_grasp @ grasp.pregrasp.pose.matrix())}
        )
        grasps.append(
            grasp.model_copy(update={"pose": pose_of(T_object_turned), "pregrasp": pregrasp})
        )
    return product.model_copy(update={"grasps": grasps})


def with_initial_angle(loaded: LoadedTask, theta0: float) -> LoadedTask:
    """The task with its product held at theta0 [rad]: the thesis' product placed in the fingers."""
    name = loaded.task.jobs[0].product
    products = {**loaded.products, name: turned_grasps(loaded.products[name], theta0)}
    return dataclasses.replace(loaded, products=products)


def planned_program(loaded: LoadedTask, speed: str):
    """The task's plan with its R4 replaced by the motion program at `speed`; the product and the
    program's segments."""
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
    segments = motion_program(planner, q_lift, held, program_of(speed))
    return with_motions(plan, segments), chosen.grasp, segments


def theta_at(series: np.ndarray, t: float) -> float:
    """True in-hand angle [rad] at the last sample at or before t [s]."""
    i = max(int(np.searchsorted(series[:, 0], t + 1e-9)) - 1, 0)
    return float(series[i, 3])


def last_leg(pivot: np.ndarray) -> tuple[int, float]:
    """Where the planned virtual joint's last monotone run begins (sample index) and its direction
    (+1 or -1) [-]: the rotation about z plans start -> -a -> +a -> start in the fingers."""
    steps = np.sign(np.diff(pivot))
    moving = np.flatnonzero(steps)
    if not len(moving):
        return 0, 0.0
    turns = moving[1:][steps[moving[1:]] != steps[moving[:-1]]]
    return (int(turns[-1]) if len(turns) else 0), float(steps[moving[-1]])


def brake_reach(series: np.ndarray, s: Segment, theta0: float, t1: float) -> dict:
    """How far the object leads the planned in-hand angle theta0 + pivot (the fingers turning about
    a still object, 3.6.2) over the last leg of a pivoting motion ending at t1 [s], lead > 0 where
    it has turned in the fingers further than planned: the only samples a grasp force, a brake
    (3.61), can act on. Its share of samples [-] and its largest and final values [rad]."""
    k, direction = last_leg(s.pivot)
    t_plan = (
        t1 - s.duration
    )  # the plan's clock, aligned on the motion's end (waits shift its start)
    inside = (series[:, 0] >= t_plan + s.t[k]) & (series[:, 0] <= t1)
    planned = theta0 + np.interp(series[inside, 0] - t_plan, s.t, s.pivot)
    lead = direction * (series[inside, 3] - planned)
    return {
        "last_leg_lead_share": float(np.mean(lead > 0.0)),
        "last_leg_lead_max": float(np.nanmax(lead)),
        "last_leg_lead_end": float(lead[-1]),
    }


def per_motion(series: np.ndarray, segments: list[Segment], start: float, end: float) -> dict:
    """Per motion: in-hand angle change [rad], largest excursion [rad], share of pivoting samples.

    Motions start at their planned times from `start` [s]; the last ends where the final rest
    begins, REST [s] before `end` [s], the stage's end, so after the controller's wait for the
    object to hang (a wait before a gripper pivot, for the force to reach f_nP, shifts the pivot
    by its few samples).
    """
    starts = start + np.r_[0.0, np.cumsum([s.duration for s in segments])]
    starts[-2:] = end - segments[-1].duration, end
    names = {m.name for m in MOTIONS}
    out = {}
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
        if s.modality:  # the gripper pivot: could braking have kept the object to the plan?
            out[s.kind].update(brake_reach(series, s, theta0, t1))
    return out


def measured(run: ExampleRun, segments: list[Segment], hang: float) -> dict:
    """One repetition's readings [rad]: the program's deviation (from the start of its first motion,
    at the hold pose, where the thesis put the object in by hand, to the end of its last), the
    same with the transfer from the tray included, per motion; the angles beside the true hang
    `hang` [rad] (reliability_hang); drops while held."""
    outcome = run.result.outcomes[0]
    stage = next((s for s in outcome.stages if s["name"] == "motions"), None)
    done = stage is not None and stage["status"] == "done"
    series = run.backend.series()
    start = stage["start"] if stage else 0.0
    first = start + segments[0].duration + segments[1].duration  # after the transfer and rest
    end = stage["end"] if done else start
    end_angle = theta_at(series, end)
    stopped = theta_at(series, end - segments[-1].duration)  # before the final rest
    return {
        "outcome": outcome.status,
        "failure": outcome.failure,
        "message": outcome.message,
        "deviation": abs(end_angle - theta_at(series, first)) if done else None,
        "deviation_with_transfer": abs(end_angle - theta_at(series, start)) if done else None,
        "deviation_before_rest": abs(stopped - theta_at(series, first)) if done else None,
        # A drop that ends the stage is stamped at its end: up to and including it.
        "drops_while_held": run.drops_before(stage["end"] + 1e-9) if stage else run.drops(),
        "motions": per_motion(series, segments, start, end) if done else {},
        **(hang_readings(theta_at(series, first), end_angle, hang) if done else {}),
    }


def repetition(
    loaded: LoadedTask, speed: str, theta0: float, seed: int, runs: Path
) -> tuple[dict, ExampleRun]:
    """Pick at theta0 [rad], run the whole program at `speed` on noise seed `seed`: its readings."""
    turned = with_initial_angle(loaded, theta0)
    plan, grasp, segments = planned_program(turned, speed)
    run = execute(turned, runs, plan, wrap=PlantProbe, seed=seed)
    readings = {"initial_angle": theta0, "noise_seed": seed, "grasp": grasp}
    R_hold = Robot.from_cell(turned.cell).T_world_grasp(segments[1].q[0])[:3, :3]
    hang = true_hang_angle(turned, grasp, R_hold)
    return {**readings, **measured(run, segments, hang)}, run


def mean_max(values: list[float]) -> dict:
    """Mean and max [rad] of some deviations (None when there are none)."""
    if not values:
        return {"mean": None, "max": None}
    return {"mean": float(np.mean(values)), "max": float(np.max(values))}


def table(repetitions: list[dict]) -> dict:
    """Mean and max of the repetitions' deviations [rad] per speed, as table 4.1 (a repetition
    without a reading, failed or dropped, counts as missing and is reported under `failed`)."""
    rows = {}
    for speed in SPEEDS:
        mine = [r for r in repetitions if r["speed"] == speed]
        values = [r["deviation"] for r in mine if r["deviation"] is not None]
        longer = [r["deviation_with_transfer"] for r in mine if r["deviation"] is not None]
        floors = [r["hang_floor"] for r in mine if r["deviation"] is not None]
        rows[speed] = {
            **mean_max(values),
            "n": len(values),
            "failed": len(mine) - len(values),
            "with_transfer": mean_max(longer),
            "hang_floor": mean_max(floors),
            "thesis": TABLE_4_1[speed],
        }
    return rows


def plant_report(loaded: LoadedTask) -> dict:
    """The plant the table was measured on: the cell's pad and sensor truth, the product's."""
    pad, tactile = loaded.cell.sim.pad, loaded.cell.sim.tactile
    truth = loaded.products[loaded.task.jobs[0].product].sim
    return {
        "pad_torsional_stiffness": pad.torsional_stiffness(),
        "pad_shear_modulus": pad.material.shear_modulus,
        "pad_k": pad.k,
        "finger_spread": pad.finger_spread,
        "torque_gain": tactile.torque_gain,
        "force_gain": tactile.force_gain,
        "product_com": list(truth.com),
        "product_mu": truth.mu,
        "source": "the cell's sim: block and the product's sim: block",
    }


def plot(run: ExampleRun, out: Path) -> Path:
    """In-hand angle and grasp force over one run."""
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


def main(out: Path, seed: int = 0, repetitions: int = REPETITIONS) -> dict:
    """Table 4.1 by the thesis' protocol into DIR/metrics.json."""
    loaded, torque = calibrated_torque_scale(load(TASK), "P_B")
    rng = np.random.default_rng(seed)
    runs = []
    for speed in SPEEDS:
        for i, theta0 in enumerate(rng.uniform(*INITIAL_ANGLES, repetitions)):
            noise = int(rng.integers(2**31))
            folder = out / "runs" / f"{speed}_{i}"
            rep, run = repetition(loaded, speed, float(theta0), noise, folder)
            runs.append({"speed": speed, **rep})
            if len(runs) == 1:
                plot(run, out)
            print(
                f"{speed} {i}: theta0 {theta0:+.3f} rad, deviation {rep['deviation']}, "
                f"{rep['outcome']}",
                flush=True,
            )
    rows = table(runs)
    metrics = {
        "product": loaded.task.jobs[0].product,
        "protocol": {
            "repetitions_per_speed": repetitions,
            "initial_angle_range": list(INITIAL_ANGLES),
            "rest_before_motions": REST,
            "rest_after_motions": REST,
            "seed": seed,
            "program": [m.kind + "_" + "xyz"[m.axis] for m in program_of("slow")],
        },
        "plant": plant_report(loaded),
        "controller": {"torque_scale": torque.report()},
        **rows,
        "drops": sum(len(r["drops_while_held"]) for r in runs),
        "repetitions": runs,
    }
    write_metrics(out, metrics)
    for speed in SPEEDS:
        row = rows[speed]
        print(
            f"{speed}: mean {row['mean']} rad, max {row['max']} rad, n {row['n']} "
            f"(thesis {row['thesis']['mean']} / {row['thesis']['max']}; "
            f"hang floor mean {row['hang_floor']['mean']})"
        )
    return metrics


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--seed", type=int, default=0, help="initial angles and noise seeds")
    parser.add_argument("--repetitions", type=int, default=REPETITIONS, help="per speed")
    args = parser.parse_args()
    main(args.out, args.seed, args.repetitions)
