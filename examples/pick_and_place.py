"""The four pick-and-place experiments of section 4.4 on the simulated action cube.

    .venv/bin/python examples/pick_and_place.py --out DIR [--only exp1 exp3]

Each experiment is a task under examples/tasks/pick_and_place/, planned by the task/grasp planner
and executed by the executor on the simulator. Reported per experiment: the planned modality
sequence of every request R1..R5 (Algorithm 1's branch and m_i1..m_iN), which request holds the
pivot, whether that is the one the thesis reports, and where the simulated physics left the product
after the fingers opened (the scene's "place" event: facing, offset, tilt), beside the camera's
verdict (`inspections`, `verdict_matches_truth`). Writes DIR/metrics.json.

Where the pivot happens. In 4.4 R4 is always a fixed grasp (m_41 = 0) and the pivots of exp. 1 and 3
are in R5, at the pre-place. The task planner defers a vertical object pivot that Algorithm 1 would do
in R4 to R5 (runner/planning/preplace.py), so exp. 3 gives R5 = (vertical object pivot, fixed) as in
the thesis. Exp. 1 runs in its own cell (examples/tasks/pick_and_place/cells/action_cube_exp1.yaml:
the shelf where a level grasp reaches the pre-place, its bottom layer too low for the level wrist), so
Algorithm 1 answers R4 with the standard plan and R5 with the gripper-pivot branch (lines 16-24).
`pivot_request` is where the plan pivots, `thesis_pivot_request` where the thesis does.
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from pathlib import Path
from typing import NamedTuple

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from experiment_run import (
    ExampleRun,
    PlantProbe,
    command_line,
    execute,
    load,
    modality_sequences,  # noqa: E402
    run_selected,
)

from runner.robot import Robot  # noqa: E402

GRIPPER_PIVOT, OBJECT_PIVOT = "gripper_pivot", "vertical_object_pivot"
RELEASE_WINDOW = 0.05  # a drop this close before the place event is the release itself [s]


def pivots(sequences: dict, branch: str) -> list[str]:
    """Requests whose Algorithm 1 branch is `branch`."""
    return [name for name, s in sequences.items() if s["branch"] == branch]


def never_pivots(sequences: dict) -> bool:
    """Every segment of every request in slipping avoidance (m = 0)."""
    return bool(sequences) and all(m == 0 for s in sequences.values() for m in s["modalities"])


def grasped_from_above(run: ExampleRun) -> bool:
    """At the grasp (end of R2) the approach axis x of the grasp frame points down (within 25°)."""
    robot = Robot.from_cell(run.loaded.cell)
    q = next(r for r in run.plan.jobs[0].chosen.requests if r.name == "R2").segments[-1].q_end
    return bool(robot.T_world_grasp(q)[2, 0] < -np.cos(np.radians(25.0)))


def camera_below_grasp(run: ExampleRun) -> bool:
    """At the end of R5 (the place) the eye-in-hand camera is below the grasp frame (camera upside down)."""
    robot = Robot.from_cell(run.loaded.cell)
    q = robot.full_q(run.plan.jobs[0].chosen.requests[-1].segments[-1].q_end)
    cell = run.loaded.cell
    return bool(
        robot.frame_pose(q, cell.robot.camera_frame)[2, 3]
        < robot.frame_pose(q, cell.robot.grasp_frame)[2, 3]
    )


def pivot_request(sequences: dict) -> str | None:
    """The request whose segments include a pivoting one (m = 1); None when nothing pivots."""
    return next((name for name, s in sequences.items() if 1 in s["modalities"]), None)


def pivots_in_r5_only(sequences: dict) -> bool:
    """R5 = (pivot m=1, fixed m=0) and every other request a single fixed-grasp segment (4.4.1, 4.4.3)."""
    return (
        bool(sequences)
        and sequences["R5"]["modalities"] == [1, 0]
        and all(s["modalities"] == [0] for name, s in sequences.items() if name != "R5")
    )


class Experiment(NamedTuple):
    """One experiment: its task file, what the thesis planned (and its Algorithm 1 branch), our check."""

    name: str
    task: str
    thesis: str
    matches: Callable[[dict, ExampleRun], bool]
    thesis_branch: str | None = None
    thesis_pivot_request: str | None = None


EXPERIMENTS = (
    Experiment(
        "exp1",
        "pick_and_place/exp1_pa_narrow_shelf.yaml",
        "4.4.1: R5 = (gripper pivot m=1, fixed grasp m=0), all others slipping avoidance",
        lambda seq, run: pivots_in_r5_only(seq) and pivots(seq, GRIPPER_PIVOT) == ["R5"],
        GRIPPER_PIVOT,
        "R5",
    ),
    Experiment(
        "exp2",
        "pick_and_place/exp2_pb_standing.yaml",
        "4.4.2: slipping avoidance in every request, no pivoting",
        lambda seq, run: never_pivots(seq),
    ),
    Experiment(
        "exp3",
        "pick_and_place/exp3_pb_knocked_over.yaml",
        "4.4.3: R5 = (vertical object pivot with the arm still m=1, fixed grasp m=0)",
        lambda seq, run: pivots_in_r5_only(seq) and pivots(seq, OBJECT_PIVOT) == ["R5"],
        OBJECT_PIVOT,
        "R5",
    ),
    Experiment(
        "exp4",
        "pick_and_place/exp4_pb_upside_down.yaml",
        "4.4.4: a grasp with the camera upside down, fixed grasp throughout",
        # The camera of this cell's URDF sits under the wrist in every horizontal front grasp,
        # so "camera upside down" tells nothing here; what sets 4.4.4 apart is the grasp from
        # above on the lying box, turned upright in a fixed grasp.
        lambda seq, run: never_pivots(seq) and grasped_from_above(run),
    ),
)


def placement(run: ExampleRun) -> dict:
    """The physics' last word on the product: its last "place" event (facing, offset [m], tilt [rad]).

    drops_before_release: the plant's "drop" events before the fingers opened (opening the
    fingers itself loses contact, which the plant also reports as a drop).
    """
    job = run.loaded.task.jobs[0].name
    placed = [e for e in run.events("place") if e["product"] == job]
    released = placed[-1]["released"] if placed else float("inf")  # it rests later
    keys = ("facing", "offset", "tilt", "upright", "on_facing", "support", "time", "released")
    return {
        "placed": {k: placed[-1].get(k) for k in keys} if placed else None,
        "drops_before_release": run.drops_before(released - RELEASE_WINDOW),
    }


def planned_turn(job) -> float:
    """Relative gripper/object turn [rad] the chosen plan asks of its pivoting segments (0 when none)."""
    if not job.feasible:
        return 0.0
    return float(
        sum(
            abs(seg.pivot_end - float(seg.pivot[0]))
            for r in job.chosen.requests
            for seg in r.segments
            if seg.modality == 1
        )
    )


def in_hand_turn(run: ExampleRun, released: float) -> float | None:
    """The plant's rotation [rad] of the product in the fingers from the pick to before the release.

    The truth the executor never sees (PlantProbe): a pivot that really slid shows here (exp. 3's
    vertical object pivot), a planned turn the fingers did not let happen does not.
    """
    s = run.backend.series()  # columns t, x, y, theta, f_n, supported
    held = s[~np.isnan(s[:, 3]) & (s[:, 0] < released - RELEASE_WINDOW)]
    return float(abs(held[-1, 3] - held[0, 3])) if len(held) else None


def run_experiment(experiment: Experiment, out: Path) -> dict:
    """Plan and execute one experiment; its metrics."""
    run = execute(load(experiment.task), out / "runs" / experiment.name, wrap=PlantProbe)
    job, outcome = run.plan.jobs[0], run.result.outcomes[0]
    sequences = modality_sequences(job)
    target = run.loaded.task.jobs[0].place
    physics = placement(run)
    placed = physics["placed"] or {}
    return {
        "task": experiment.task,
        "thesis": experiment.thesis,
        "grasp": job.chosen_grasp,
        "failed_grasps": {
            a.grasp: f"{a.failed_request}: {a.reason}" for a in job.attempts if not a.feasible
        },
        "requests": sequences,
        "matches_thesis": bool(sequences) and experiment.matches(sequences, run),
        "pivot_request": pivot_request(sequences),
        "pivot_branch": sequences[pivot_request(sequences)]["branch"]
        if pivot_request(sequences)
        else None,
        "thesis_branch": experiment.thesis_branch,
        "thesis_pivot_request": experiment.thesis_pivot_request,
        "camera_below_grasp_at_place": camera_below_grasp(run) if job.feasible else None,
        "grasped_from_above": grasped_from_above(run) if job.feasible else None,
        "outcome": outcome.status,
        "failure": outcome.failure,
        "message": outcome.message,
        "target": f"{target.fixture}/{target.layer}/{target.facing}",
        "target_tilt": target.tilt,
        **physics,
        "placed_in_facing": bool(placed.get("on_facing"))
        and placed.get("facing") == f"{target.fixture}/{target.layer}/{target.facing}"
        and not physics["drops_before_release"],
        "verdict_matches_truth": outcome.verdict_matches_truth,
        "inspections": [i.to_dict() for i in outcome.inspections],
        "pivots": outcome.metrics.get("pivots", []),
        "max_f_n": outcome.metrics.get("max_f_n"),
        "planned_pivot_turn": planned_turn(job),
        "in_hand_turn": in_hand_turn(run, placed.get("released", float("inf"))),
        "servo_correction": outcome.metrics.get("object_pose_correction", []),
        "planning_wall": run.planning_wall,
        "execution_wall": run.execution_wall,
        "sim_time": outcome.sim_time,
    }


def summary_line(name: str, m: dict) -> str:
    """One line per experiment for a person."""
    seq = " ".join(f"{r}{s['modalities']}" for r, s in m["requests"].items()) or "no plan"
    placed = m["placed"] or {}
    return (
        f"{name}: {seq} thesis-match={m['matches_thesis']} outcome={m['outcome']} {m['failure'] or ''} "
        f"placed={placed.get('facing')} on_facing={placed.get('on_facing')} tilt={placed.get('tilt')} "
        f"turn planned={m['planned_pivot_turn']:.3f} in-hand={m['in_hand_turn']}"
    )


def main(out: Path, only: list[str] | None = None) -> dict:
    """Run the experiments (all, or the named ones) and write DIR/metrics.json."""
    return run_selected(EXPERIMENTS, run_experiment, out, only, summary_line)


if __name__ == "__main__":
    command_line(main, __doc__, [e.name for e in EXPERIMENTS])
