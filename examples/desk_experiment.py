"""Desk experiment of section 4.1.1 (tables 4.2 and 4.3): pick from the floor, place on a desk, object hanging.

    .venv/bin/python examples/desk_experiment.py --out DIR [--seed S] [--time-limit T]

The product stands on the floor and is placed standing on a desk; the vertical-object planner of
section 4.1 keeps it hanging throughout. Start and goal relative angles alpha_s, alpha_g (0 = vertical
gripper) are each in {-pi/2, -pi/4, 0, pi/4, pi/2, free}. Prints the planning-time table [s] per desk
('-' = no solution; free angles chosen by the planner in parentheses) and writes DIR/metrics.json.

Scaled to the iiwa on the floor: the low desk is 0.2 m as in the thesis; the high desk is put at the
edge of this arm's workspace (0.9 m, where a horizontal gripper just cannot reach) as the thesis' 1.31 m
desk was for its taller mobile UR5. On the desk the fingers close along world x, so alpha = pi/2 points
the gripper away from the robot.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np

from runner import strict_json
from runner.config import ConfigLoader
from runner.config.fixture import Box
from runner.planning.exceptions import PlanningError
from runner.planning.manipulator_planner import ManipulatorPlanner
from runner.planning.motion_planner import PlannerSettings
from runner.planning.vertical_object_planner import VerticalObjectPlanner
from runner.registry import SkillRegistry
from runner.robot import Robot
from runner.world import HeldObject, World

ANGLES: list[float | None] = [-math.pi / 2, -math.pi / 4, 0.0, math.pi / 4, math.pi / 2, None]
LABELS = ["-pi/2", "-pi/4", "0", "pi/4", "pi/2", "free"]
SHIPPED_CELL = Path(__file__).resolve().parent.parent / "cells" / "action_cube.yaml"
DESKS = {"low": 0.2, "high": 0.9}
HOME = np.array([0.0, 0.35, 0.0, -1.45, 0.0, 1.2, 0.0])
SIZE = np.array([0.06, 0.075, 0.19])  # object E stand-in, P_B-sized [m]
GRASP_Z = 0.165  # top grasp 2.5 cm under the top face [m]


def translation(x: float, y: float, z: float) -> np.ndarray:
    """Pure translation (4x4)."""
    T = np.eye(4)
    T[:3, 3] = (x, y, z)
    return T


def T_object_grasp() -> np.ndarray:
    """Top grasp: approach straight down, fingers closing along the object's y (alpha = 0)."""
    T = translation(0.0, 0.0, GRASP_Z)
    T[:3, :3] = [[0, -1, 0], [0, 0, 1], [-1, 0, 0]]
    return T


def held_object() -> HeldObject:
    """Object E stand-in held with the top grasp; CoM at its centre."""
    return HeldObject(
        "object_E",
        SIZE,
        np.linalg.inv(T_object_grasp()),
        np.array([0.0, 0.0, SIZE[2] / 2]),
        SIZE[1] / 2,
    )


def floor() -> Box:
    """The floor the robot and the object stand on (z = 0)."""
    return Box("floor", translation(0.3, 0.0, -0.05), np.array([2.0, 2.0, 0.1]))


def desk(height: float) -> list[Box]:
    """A desk to the robot's left."""
    return [Box("desk", translation(0.0, 0.75, height / 2), np.array([0.6, 0.4, height]))]


def goal_pose(height: float) -> np.ndarray:
    """Object goal on the surface at `height` [m], turned so the fingers close along world x."""
    goal = translation(0.0, 0.62, height + 0.01)
    goal[:3, :3] = [[0, -1, 0], [1, 0, 0], [0, 0, 1]]
    return goal


def cell(
    robot: Robot,
    boxes: list[Box],
    goal: np.ndarray,
    alpha_s: float | None,
    alpha_g: float | None,
    seed: int,
    time_limit: float,
) -> dict:
    """One table cell: planning time [s] and the angles, or the failure reason."""
    world = World(robot, [floor(), *boxes], held_object())
    planner = ManipulatorPlanner(
        robot,
        world,
        PlannerSettings(time_limit=time_limit, seed=seed),
        rng=np.random.default_rng(seed),
    )
    start = translation(0.6, 0.0, 0.0)
    try:
        plan = VerticalObjectPlanner(planner).plan(
            start, goal, alpha_s, alpha_g, robot.full_q(HOME, 0.0, SIZE[1] / 2)
        )
    except PlanningError as error:
        return {"ok": False, "reason": error.reason}
    pivoting = float(np.mean(plan.segment.modality_samples))
    return {
        "ok": True,
        "planning_time": plan.planning_time,
        "alpha_start": plan.alpha_start,
        "alpha_goal": plan.alpha_goal,
        "duration": plan.segment.duration,
        "pivoting_fraction": pivoting,
        "switches": len(plan.switches),
    }


def table(
    results: dict[tuple[int, int], dict],
    rows: range = range(len(LABELS)),
    columns: range = range(len(LABELS)),
) -> str:
    """Text table like 4.2/4.3/4.5: rows alpha_s, columns alpha_g."""
    lines = ["alpha_s \\ alpha_g".ljust(18) + "".join(LABELS[j].rjust(22) for j in columns)]
    for i in rows:
        label, row = LABELS[i], []
        for j in columns:
            r = results[(i, j)]
            text = "-" if not r["ok"] else f"{r['planning_time']:.2f}"
            if r["ok"] and (ANGLES[i] is None or ANGLES[j] is None):
                text += f" ({r['alpha_start']:.2f},{r['alpha_goal']:.2f})"
            row.append(text.rjust(22))
        lines.append(label.ljust(18) + "".join(row))
    return "\n".join(lines)


def shipped_robot() -> Robot:
    """The arm of the shipped cell (cells/action_cube.yaml), validated as `run` loads it."""
    loader = ConfigLoader(SkillRegistry())
    cell = loader.load(SHIPPED_CELL, "cell")
    if cell is None:
        raise SystemExit("\n".join(str(issue) for issue in loader.issues))
    return Robot.from_cell(cell)


def experiment_args(doc: str) -> argparse.Namespace:
    """--out (created), --seed and --time-limit, shared by the section 4.1.1 experiments."""
    parser = argparse.ArgumentParser(description=doc.splitlines()[0])
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--time-limit", type=float, default=2.0)
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    return args


def grid(robot: Robot, obstacles: list, height: float, args: argparse.Namespace) -> dict:
    """Every (start angle, goal angle) cell of the table for one scene."""
    return {
        (i, j): cell(robot, obstacles, goal_pose(height), a, b, args.seed, args.time_limit)
        for i, a in enumerate(ANGLES)
        for j, b in enumerate(ANGLES)
    }


def main() -> None:
    args = experiment_args(__doc__)
    robot = shipped_robot()
    metrics = {}
    for name, height in DESKS.items():
        results = grid(robot, desk(height), height, args)
        print(f"\nDesk {name} ({height} m): planning time [s]\n{table(results)}")
        metrics[name] = {
            "height": height,
            "cells": {f"{LABELS[i]}|{LABELS[j]}": r for (i, j), r in results.items()},
            "solved": sum(r["ok"] for r in results.values()),
        }
    (args.out / "metrics.json").write_text(strict_json.dumps(metrics, indent=2))


if __name__ == "__main__":
    main()
