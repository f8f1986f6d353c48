"""Where P_B hangs in the fingers at the hold pose of table 4.1, from the plant's truth.

A gripper pivot (3.6.2) at f_nP = k_s f_t / mu (3.54) lets the object turn until its CoM is
below the grasp point (4.1); the motion program ends with one (the rotation about the pivot
axis), so the in-hand angle at its end is that hanging angle, give or take the friction torque
the pads still carry at f_nP. A repetition whose object starts off its hang therefore deviates
by at least |hang - start| whatever the controller does while it pivots: the floor reported
beside each deviation. Examples only: the truth is read for the metrics, never by the controller.
"""

from __future__ import annotations

import numpy as np

from runner.backends.sim.object_truth import truth_from_config
from runner.config import LoadedTask
from runner.robot import hanging_angle


def true_hang_angle(loaded: LoadedTask, grasp: str, R_world_grasp: np.ndarray) -> float:
    """In-hand angle [rad] (the plant's, as PlantProbe samples it) at which the true CoM hangs
    straight below the grasp point, the grasp frame at R_world_grasp (3, 3): (4.1) on the plant's
    CoM (the product's sim: block) in the grasp `grasp`."""
    product = loaded.products[loaded.task.jobs[0].product]
    truth = truth_from_config(product, product.grasp(grasp).pose.matrix())
    return hanging_angle(R_world_grasp, np.array([*truth.com, 0.0]))


def hang_readings(start: float, end: float, hang: float) -> dict:
    """A repetition's angles [rad]: at the start of the motions, at the end, the true hang, the
    floor |hang - start| a gripper pivot at the end leaves, and the end's offset from the hang."""
    return {
        "start_angle": start,
        "end_angle": end,
        "hang_angle": hang,
        "hang_floor": abs(hang - start),
        "end_off_hang": end - hang,
    }
