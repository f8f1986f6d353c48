"""Shelf experiment of section 4.1.1 (table 4.5): pick from the floor, place on four shelf layers, object hanging.

    .venv/bin/python examples/shelf_experiment.py --out DIR [--seed S] [--time-limit T]

Same planner and object as examples/desk_experiment.py, but the goal is a shelf layer with the next
board above it, which removes most goal angles. The thesis' layers at 0.2, 0.6, 0.93 and 1.31 m (mobile
UR5) are scaled to this iiwa on the floor as 0.2, 0.45, 0.7 and 0.9 m, with 0.3 m between boards.
Prints the planning-time table per layer like table 4.5 and writes DIR/metrics.json.
"""

from __future__ import annotations

import numpy as np
from desk_experiment import ANGLES, LABELS, experiment_args, grid, shipped_robot, table, translation

from runner import strict_json
from runner.config.fixture import Box

LAYERS = (0.2, 0.45, 0.7, 0.9)
CLEARANCE = 0.3  # board to the board above [m]
BOARD = 0.02  # board thickness [m]


def shelf(height: float) -> list[Box]:
    """Shelf to the robot's left, open towards it: the layer's board, the board above and a back panel."""
    depth, width = 0.3, 0.6
    centre = (0.0, 0.75)
    boards = [
        Box(f"board@{z:.2f}", translation(*centre, z - BOARD / 2), np.array([width, depth, BOARD]))
        for z in (height, height + CLEARANCE + BOARD)
    ]
    legs = Box(
        "below",
        translation(*centre, (height - BOARD) / 2),
        np.array([width, depth, height - BOARD]),
    )
    back = Box(
        "back",
        translation(centre[0], centre[1] + depth / 2, (height + CLEARANCE) / 2 + 0.1),
        np.array([width, BOARD, height + CLEARANCE + 0.2]),
    )
    return boards + [legs, back]


def main() -> None:
    args = experiment_args(__doc__)
    robot = shipped_robot()
    metrics = {}
    for height in LAYERS:
        results = grid(robot, shelf(height), height, args)
        print(f"\nShelf layer at {height} m: planning time [s]\n{table(results)}")
        metrics[f"{height:.2f}"] = {
            "cells": {f"{LABELS[i]}|{LABELS[j]}": r for (i, j), r in results.items()},
            "solved": sum(r["ok"] for r in results.values()),
            "solved_fixed_angles": sum(
                r["ok"]
                for (i, j), r in results.items()
                if ANGLES[i] is not None and ANGLES[j] is not None
            ),
        }
    (args.out / "metrics.json").write_text(strict_json.dumps(metrics, indent=2))


if __name__ == "__main__":
    main()
