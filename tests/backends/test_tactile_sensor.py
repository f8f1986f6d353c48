"""The fingertip sensors: 500 Hz samples in the finger frames, Gaussian noise, drifting bias."""

from __future__ import annotations

import numpy as np
import pytest

from runner.backends.sim.tactile_sensor import (
    T_grasp_tactile,
    TactileParams,
    TactileSensors,
    pad_loads_in_tactile,
)

FRICTION = np.array(
    [0.1, -0.5, 0.01]
)  # what a pad applies to the object, in G: f_x, f_y [N], tau_z [N m]


def test_the_sensor_reads_the_reaction_of_the_pad_friction_in_its_own_frame() -> None:
    """R_grasp_tactile^T (reaction in G) = the reading; the normal load on each pad is +f_n on z."""
    loads = pad_loads_in_tactile(np.array([FRICTION, FRICTION]), (6.0, 6.0))
    for row, (finger, side) in enumerate((("left", 1.0), ("right", -1.0))):
        force, torque = loads[row, :3], loads[row, 3:]
        R = T_grasp_tactile(finger, 0.05)[:3, :3]
        reaction_force = np.array([-FRICTION[0], -FRICTION[1], side * 6.0])  # object on pad, in G
        reaction_torque = np.array([0.0, 0.0, -FRICTION[2]])
        assert np.allclose(force, R.T @ reaction_force) and force[2] == pytest.approx(6.0)
        assert np.allclose(torque, R.T @ reaction_torque)


def test_the_two_fingers_see_mirrored_torques_of_one_friction_wrench() -> None:
    """Same friction on both pads: the torques about the pad normals have opposite signs (B.6-B.8)."""
    loads = pad_loads_in_tactile(np.array([FRICTION, FRICTION]), (5.0, 5.0))
    assert loads[0, 5] == pytest.approx(-loads[1, 5])


def test_noise_has_the_configured_spread_and_the_bias_drifts_slowly() -> None:
    params = TactileParams(force_noise=0.02, torque_noise=2e-4, bias_drift=0.005)
    sensors = TactileSensors(params, np.random.default_rng(1))
    samples = np.array(
        [sensors.sample(i / 500, np.zeros((2, 6)))["left"].force for i in range(5000)]
    )
    detrended = np.diff(samples[:, 0]) / np.sqrt(2)
    assert np.std(detrended) == pytest.approx(0.02, rel=0.1)
    assert 0.0 < np.abs(sensors.bias[:, :3]).max() < 0.1  # drifted, but stays bounded
    assert not np.allclose(sensors.bias[0], sensors.bias[1])  # each finger drifts its own way


def test_the_true_sensor_reads_through_its_gain_cross_talk_and_offset_origin() -> None:
    """Noise-free: 5 N normal reads 5 gain on z and 5 gain c on x, y; about an origin d 0.5 mm off
    along y (tau about d is tau - d x f) 2 N along x reads tau_z = gain_t 0.0005 * 2 and the
    normal force tau_x = -gain_t 0.0005 * 5."""
    params = TactileParams(
        force_noise=0.0,
        torque_noise=0.0,
        bias_drift=0.0,
        force_gain=0.97,
        torque_gain=0.92,
        cross_talk=0.01,
        origin_offset=(0.0, 0.0005, 0.0),
    )
    sensors = TactileSensors(params, np.random.default_rng(0))
    load = np.array([[2.0, 0.0, 5.0, 0.0, 0.0, 0.0], [0.0, 0.0, 5.0, 0.0, 0.0, 0.0]])
    left, right = (sensors.sample(0.0, load)[f] for f in ("left", "right"))
    assert right.force == pytest.approx([0.97 * 0.05, 0.97 * 0.05, 0.97 * 5.0])
    assert left.force[0] == pytest.approx(0.97 * (2.0 + 0.05))
    assert left.torque[2] == pytest.approx(0.92 * 0.0005 * 2.0)
    assert right.torque == pytest.approx([-0.92 * 0.0005 * 5.0, 0.0, 0.0])
