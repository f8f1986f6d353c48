"""The torsional rub of appendix B.2, eq. (B.2): the torque scale the controller reads torques with.

The fingers grip the fixed product (its rig, as for the translational rub) and turn about the
grasp axis at a few constant speeds, back and forth, resting after each stroke. While the patch
slides, each finger carries its maximum friction torque tau_nmax = 2 mu xi_k nu_k delta
f_n^(gamma+1) (2.28) plus a viscous part. The thesis read xi_k nu_k from (B.2) with the rub's mu
and its own pad's delta, gamma, and picked k from it. Here the ratio of the measured tau_nmax to
the one the controller's model predicts (its believed pad, the translational rub's mu) is kept
as one number, the torque scale: whatever makes torques read off the model (a sensor's torque
gain, the pad's true delta, gamma, k) is in it, and the controller divides measured torques by it
(skills.modal_grasp). Without it a sensor reading 8 % low makes f_nLS (3.48) low by as much and
eats most of the k_s = 1.1 margin, and biases the observer's y - g (3.32)-(3.33).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from runner.api import Backend
from runner.api.robot_model import Robot
from skills.contact import ContactParams, TorqueScaleFit, fit_torque_scale
from skills.rub_calibration import RubRecord, RubSettings, RubStream, held_in_rig

ROTATION_Z = np.array([0.0, 0, 0, 0, 0, 1.0])  # the torsional rub: about the grasp axis z
# Speeds [rad/s] and stroke [rad]: strokes of 0.5 s or more, so that the arm's wrist reaches
# the set speed in the stroke's first half (its servo lags ~0.1 s) and the pad, ~0.7 N m/rad,
# has unwound the previous stroke's twist (~0.05 rad) before the settled half is read.
TORSIONAL = RubSettings(f_n=5.0, speeds=(0.1, 0.2, 0.3, 0.4), stroke=0.3, rest=0.3)


class TorqueCalibration(NamedTuple):
    """The torque-scale fit and the torsional rub it came from."""

    fit: TorqueScaleFit
    record: RubRecord


def torsional_rub(
    backend, robot: Robot, rig, settings: RubSettings = TORSIONAL, frame: str | None = None
) -> RubRecord:
    """Grip, then one stroke per speed [rad/s] about the grasp z axis, alternating sign, each
    followed by a rest; settings.stroke [rad]."""
    rig.grip(settings.f_n)
    frame = robot.grasp_frame if frame is None else frame
    rub = RubStream(backend, robot, rig, settings, frame, ROTATION_Z)
    rub.stream(np.zeros(6), settings.rest, 0)
    for k, speed in enumerate(settings.speeds, start=1):
        twist = speed * ROTATION_Z * (1.0 if k % 2 else -1.0)
        rub.stream(twist, settings.stroke / speed, k)
        rub.stream(np.zeros(6), settings.rest, -k)
    return rub.recorder.record()


def estimate_torque_scale(record: RubRecord, params: ContactParams) -> TorqueScaleFit:
    """The torque scale (B.2) from the settled strokes of a torsional rub, `params` the
    controller's contact model (believed pad, the translational rub's mu)."""
    sliding = record.phase > 0
    return fit_torque_scale(record.tau_n[sliding], record.f_n[sliding], record.v_t[sliding], params)


def calibrate_torque_on(
    backend: Backend,
    cell,
    product,
    mu: float,
    grasp: str | None = None,
    settings: RubSettings = TORSIONAL,
) -> TorqueCalibration:
    """The torsional rub on a connected `backend` in the product's `grasp` (default: its first).

    mu [-]: the product's friction as the translational rub found it (skills.rub_calibration).
    """
    robot, rig = held_in_rig(backend, cell, product, grasp)
    record = torsional_rub(backend, robot, rig, settings, cell.robot.grasp_frame)
    pad = cell.pad
    params = ContactParams(mu=mu, beta_A=0.0, delta=pad.delta, gamma=pad.gamma, k=pad.k)
    return TorqueCalibration(estimate_torque_scale(record, params), record)
