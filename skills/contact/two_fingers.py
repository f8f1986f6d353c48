"""One external wrench and one grasp force from two sensorised fingers, eqs. (B.6)-(B.8).

Frame: `grasp` (the common frame at the CoP, z along the actuation axis, see the project
conventions); each finger's wrench is the friction it applies to the object, expressed
in that frame. Contact frame (Section 3.2): y along the tangential force, z = grasp z.
"""

from __future__ import annotations

import math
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

    def per_finger(self) -> "GraspWrench":
        """The equivalent single symmetric contact (half wrench, half grasp force), remark 3.4."""
        return GraspWrench(0.5 * self.f_t, 0.5 * self.tau_n, 0.5 * self.f_n, self.t_hat)

    def cor_position(self, c: float) -> np.ndarray:
        """CoR position [m] in the grasp frame, shape (3,): c along the contact x = y x z."""
        ty_x, ty_y = self.t_hat
        return np.array([c * ty_y, -c * ty_x, 0.0])


def combine_fingers(force_1: np.ndarray, torque_1: np.ndarray, force_2: np.ndarray,
                    torque_2: np.ndarray) -> GraspWrench:
    """f_m = f_1 + f_2, tau_m = tau_1 + tau_2, f_n = |f_n1| + |f_n2|; eqs. (B.6)-(B.8).

    Inputs shape (3,), grasp frame; forces [N], torques [N m].
    """
    f_m = np.asarray(force_1, dtype=float) + np.asarray(force_2, dtype=float)
    tau_m = np.asarray(torque_1, dtype=float) + np.asarray(torque_2, dtype=float)
    f_n = abs(float(force_1[2])) + abs(float(force_2[2]))
    f_t = math.hypot(float(f_m[0]), float(f_m[1]))
    # With no tangential load the contact y-axis is arbitrary; grasp y keeps it defined.
    t_hat = (float(f_m[0]) / f_t, float(f_m[1]) / f_t) if f_t > 0.0 else (0.0, 1.0)
    return GraspWrench(f_t, float(tau_m[2]), f_n, t_hat)
