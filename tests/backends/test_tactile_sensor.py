"""The fingertip sensors: 500 Hz samples in the finger frames, Gaussian noise, drifting bias."""

from __future__ import annotations

import numpy as np
import pytest

from runner.backends.sim.tactile_sensor import T_grasp_tactile, TactileParams, TactileSensor, pad_load_in_grasp


def test_each_finger_sees_the_normal_load_as_positive_z() -> None:
    for finger in ("left", "right"):
        force, torque = pad_load_in_grasp(np.array([0.1, -0.5, 0.01]), 6.0, finger)
        R = T_grasp_tactile(finger, 0.05)[:3, :3]
        assert (R.T @ force)[2] == pytest.approx(6.0)


def test_the_two_fingers_see_mirrored_torques_of_one_friction_wrench() -> None:
    """Same friction on both pads: the torques about the pad normals have opposite signs (B.6-B.8)."""
    fr = np.array([0.0, 0.5, 0.01])
    taus = []
    for finger in ("left", "right"):
        _, torque = pad_load_in_grasp(fr, 5.0, finger)
        taus.append((T_grasp_tactile(finger, 0.05)[:3, :3].T @ torque)[2])
    assert taus[0] == pytest.approx(-taus[1])


def test_noise_has_the_configured_spread_and_the_bias_drifts_slowly() -> None:
    params = TactileParams(force_noise=0.02, torque_noise=2e-4, bias_drift=0.005)
    sensor = TactileSensor("left", params, np.random.default_rng(1))
    samples = np.array([sensor.sample(i / 500, np.zeros(3), np.zeros(3), np.eye(3)).force
                        for i in range(5000)])
    detrended = np.diff(samples[:, 0]) / np.sqrt(2)
    assert np.std(detrended) == pytest.approx(0.02, rel=0.1)
    assert 0.0 < np.abs(sensor.bias[:3]).max() < 0.1  # drifted, but stays bounded
