"""One external wrench and one grasp force from two sensorised fingers, eqs. (B.6)-(B.8).

Frame: `grasp` (the common frame at the CoP, z along the actuation axis, see the project
conventions); each finger's wrench is the friction it applies to the object, expressed
in that frame. Contact frame (Section 3.2): y along the tangential force, z = grasp z.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import NamedTuple

import numpy as np


class GraspWrench(NamedTuple):
    """Combined load: f_t = |tangential force| [N] (contact-frame y), tau_n [N m] about z, f_n [N].

    t_hat (shape (2,)) is the contact-frame y-axis in grasp-frame xy; f_n is eq. (B.8).
    """

    f_t: float
    tau_n: float
    f_n: float
    t_hat: tuple[float, float]

    def per_finger(self) -> GraspWrench:
        """The equivalent single symmetric contact (half wrench, half grasp force), remark 3.4."""
        return GraspWrench(0.5 * self.f_t, 0.5 * self.tau_n, 0.5 * self.f_n, self.t_hat)

    def cor_position(self, c: float) -> np.ndarray:
        """CoR position [m] in the grasp frame, shape (3,): c along the contact x = y x z."""
        ty_x, ty_y = self.t_hat
        return np.array([c * ty_y, -c * ty_x, 0.0])


def combine_fingers(
    force_1: np.ndarray, torque_1: np.ndarray, force_2: np.ndarray, torque_2: np.ndarray
) -> GraspWrench:
    """f_m = f_1 + f_2, tau_m = tau_1 + tau_2, f_n = |f_n1| + |f_n2|; eqs. (B.6)-(B.8).

    Inputs shape (3,), grasp frame; forces [N], torques [N m].
    """
    # Python floats, the same sums as numpy's: called at every control sample, on 3-vectors.
    f1, f2 = (np.asarray(f, dtype=float).tolist() for f in (force_1, force_2))
    return combine_finger_floats(f1, float(torque_1[2]), f2, float(torque_2[2]))


def combine_finger_floats(
    force_1: Sequence[float], tau_1: float, force_2: Sequence[float], tau_2: float
) -> GraspWrench:
    """combine_fingers on floats: forces (f_x, f_y, f_z) [N] and torques about z [N m] of each
    finger, grasp frame (the only torque component (B.7) needs)."""
    (f1x, f1y, f1z), (f2x, f2y, f2z) = force_1, force_2
    f_x, f_y = f1x + f2x, f1y + f2y
    tau_n = tau_1 + tau_2
    f_t = math.hypot(f_x, f_y)
    # With no tangential load the contact y-axis is arbitrary; grasp y keeps it defined.
    t_hat = (f_x / f_t, f_y / f_t) if f_t > 0.0 else (0.0, 1.0)
    return GraspWrench(f_t, tau_n, abs(f1z) + abs(f2z), t_hat)
