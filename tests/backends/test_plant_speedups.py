"""The plant's faster formulations compute the very numbers of the plain ones they replaced."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from runner.backends.sim.bristle_field import BristleField
from runner.backends.sim.contact_patch import PadParams, unit_patch
from runner.backends.sim.in_hand_object import InHandObject, static_frame
from runner.backends.sim.mujoco_scene import _nlerp
from runner.backends.sim.sim_backend import SimBackend
from runner.backends.sim.tactile_sensor import T_grasp_tactile, TactileParams, TactileSensors
from runner.config.loader import ConfigLoader
from runner.registry import SkillRegistry
from tests.backends.conftest import R_WORLD_GRASP_VERTICAL_PLANE as R_VERTICAL

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def cell():
    loaded = ConfigLoader(SkillRegistry()).load(ROOT / "cells" / "action_cube.yaml", "cell")
    assert loaded is not None
    return loaded


def array_servo_step(arm, dt: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The servo step on (n,) arrays, as the arm computed it before it went joint by joint."""
    wn = arm.params.bandwidth
    a = np.maximum(
        np.minimum(wn * wn * (arm.q_set - arm.q) - 2.0 * wn * arm.v, arm.a_max), -arm.a_max
    )
    v = np.maximum(np.minimum(arm.v + a * dt, arm.v_max), -arm.v_max)
    q = np.maximum(np.minimum(arm.q + v * dt, arm.upper), arm.lower)
    v[(q == arm.lower) | (q == arm.upper)] = 0.0
    return q, v, (v - arm.v) / dt


def test_the_servo_step_equals_the_array_formula_bit_for_bit(cell):
    arm = SimBackend.from_cell(cell).sim.arm
    rng = np.random.default_rng(3)
    for _ in range(300):  # far targets saturate speed and acceleration; some run into a limit
        arm.command(arm.q + rng.normal(0.0, 1.5, arm.q.shape))
        want = array_servo_step(arm, 0.004)
        arm.step(0.004)
        for got, expected in zip((arm.q, arm.v, arm.a), want):
            assert np.array_equal(got, expected)


def test_the_servo_stops_a_joint_at_its_limit_as_before(cell):
    arm = SimBackend.from_cell(cell).sim.arm
    arm.command(arm.upper + 1.0)
    for _ in range(2000):
        want = array_servo_step(arm, 0.004)
        arm.step(0.004)
        assert all(np.array_equal(g, w) for g, w in zip((arm.q, arm.v, arm.a), want))
    assert np.array_equal(arm.q, arm.upper)


def test_nlerp_equals_normalised_lerp_by_norm_bit_for_bit():
    rng = np.random.default_rng(0)
    s = (np.arange(1, 6) / 5)[:, None, None]
    for scale in (1e-9, 1e-4, 1.0):
        q0 = rng.normal(size=(14, 4))
        q0 /= np.linalg.norm(q0, axis=1, keepdims=True)
        q1 = q0 + scale * rng.normal(size=(14, 4))
        q1 /= np.linalg.norm(q1, axis=1, keepdims=True)
        q1[::3] *= -1.0  # the far hemisphere: flipped
        sign = np.where(np.sum(q0 * q1, axis=-1, keepdims=True) < 0.0, -1.0, 1.0)
        q = (1.0 - s) * q0 + s * sign * q1
        assert np.array_equal(_nlerp(q0, q1, s), q / np.linalg.norm(q, axis=-1, keepdims=True))


def test_readings_formed_when_read_equal_those_formed_at_each_sample(cell):
    params = TactileParams.from_truth(cell.sim.tactile)
    eager = TactileSensors(params, np.random.default_rng(5))
    lazy = TactileSensors(params, np.random.default_rng(5))
    load = np.array([[0.1, -0.2, 3.0, 0.0, 0.0, 0.01], [0.1, 0.2, 3.0, 0.0, 0.0, -0.01]])
    for i in range(1200):  # past a batch of draws; most lazy samples are never read
        readings = eager.sample(i / 500, load if i % 2 else None)
        lazy.record(i / 500, load if i % 2 else None)
        if i % 7 == 0:
            for finger, w in readings.items():
                got = lazy.last[finger]
                assert np.array_equal(got.force, w.force) and np.array_equal(got.torque, w.torque)
                assert got.timestamp == w.timestamp and got.frame == w.frame


def plain_readings(params: TactileParams, seed: int, loads: list) -> list[np.ndarray]:
    """Each sample's reading (2, 6) by the plain recursion: the bias drifts at every sample."""
    rng, sensors = np.random.default_rng(seed), TactileSensors(params, np.random.default_rng(0))
    decay, drift_step, noise, A_T = (
        sensors._decay,
        sensors._drift_step,
        sensors._noise,
        params.reading_matrix().T,
    )
    bias, out = np.zeros((2, 6)), []
    for i, load in enumerate(loads):
        if i % 500 == 0:
            draws = rng.standard_normal((500, 2, 12))
        bias *= decay
        bias += drift_step * draws[i % 500, :, :6]
        reading = noise * draws[i % 500, :, 6:] + bias
        out.append(reading if load is None else reading + load @ A_T)
    return out


def test_a_bias_drifted_when_read_equals_the_per_sample_recursion_bit_for_bit(cell):
    params = TactileParams.from_truth(cell.sim.tactile)
    load = np.array([[0.1, -0.2, 3.0, 0.0, 0.0, 0.01], [0.1, 0.2, 3.0, 0.0, 0.0, -0.01]])
    loads = [load if i % 3 else None for i in range(1300)]
    want = plain_readings(params, 9, loads)
    lazy = TactileSensors(params, np.random.default_rng(9))
    for i, sample_load in enumerate(loads):
        lazy.record(i / 500, sample_load)
        if i % 11 == 0 or i in (499, 500, 999):  # reads far apart, some across a batch of draws
            got = np.vstack([np.r_[w.force, w.torque] for w in lazy.last.values()])
            assert np.array_equal(got, want[i])


def test_a_clipped_arm_command_equals_numpys_clip_bit_for_bit(cell):
    arm = SimBackend.from_cell(cell).sim.arm
    rng = np.random.default_rng(4)
    for _ in range(200):
        q = rng.normal(0.0, 3.0, arm.q.shape)
        arm.command(q)
        assert np.array_equal(arm.q_set, np.maximum(np.minimum(q, arm.upper), arm.lower))


def test_the_sensor_frames_equal_the_written_out_matrices_bit_for_bit():
    for width in (0.0, 0.0123456789, 0.05, 0.11):
        left = [[1.0, 0, 0, 0], [0, 1.0, 0, 0], [0, 0, 1.0, width / 2.0], [0, 0, 0, 1.0]]
        right = [[1.0, 0, 0, 0], [0, -1.0, 0, 0], [0, 0, -1.0, -width / 2.0], [0, 0, 0, 1.0]]
        assert T_grasp_tactile("left", width).tobytes() == np.array(left).tobytes()
        assert T_grasp_tactile("right", width).tobytes() == np.array(right).tobytes()


def test_a_pad_wrench_read_later_equals_the_one_read_at_the_sample_bit_for_bit(block):
    """The deferred read-out of a tactile sample holds that sample's state, whatever comes after:
    steps, a weaker and a re-shaping force, a release."""
    obj = InHandObject(block, PadParams(spread=0.04), 1e-3)
    obj.set_normal_forces((5.0, 4.0))
    motion, samples = static_frame(R_VERTICAL), []
    for i in range(60):
        if i % 20 == 10:
            obj.set_normal_forces((4.0, 4.0) if i < 40 else (2.0, 3.5))
        samples.append((obj.pad_wrenches_later(), obj.pad_wrenches()))
        obj.step(motion, 1 + i % 2)
    obj.field.release()
    for later, now in samples:
        assert later().tobytes() == now.tobytes()


def test_the_patch_shaped_per_pad_equals_the_repeated_element_formulas_bit_for_bit():
    """Broadcast per pad, the geometry and the Coulomb limits are the plain (M,) formulas'."""
    pad = PadParams(spread=0.04)
    field = BristleField(pad, 0.7, 900.0, 1e-3)
    unit = unit_patch(pad.k, pad.rings)
    tiled = [np.tile(a, 2) for a in (unit.u_x, unit.u_y, unit.area, unit.load)]
    finger = np.repeat(np.asarray(pad.finger_factors(2)), unit.load.size)
    for f_n in ([5.0, 4.0], [0.3, 7.9], [0.0, 2.0], [6.0, 6.0]):
        field.set_normal_forces(np.array(f_n))
        f = np.maximum(np.array(f_n), 0.0)
        rho = np.repeat(pad.delta * f**pad.gamma, unit.load.size)
        P = rho * np.vstack(tiled[:2])
        area = rho * rho * tiled[2]
        sigma0 = pad.shear_stiffness * area * finger
        g = 0.7 * np.repeat(f, unit.load.size) * tiled[3] * finger
        want = {
            "P": P,
            "rot": np.vstack([-P[1], P[0]]),
            "moments": np.vstack([np.ones_like(rho), P, (P * P).sum(0)]),
            "sigma0": sigma0,
            "beta": 900.0 * area,
            "g": g,
            "rate": -sigma0 * 1e-3 / np.maximum(g, 1e-12),
            "stiffness": sigma0 * (1.0 + pad.micro_damping / 2e-3),
        }
        got = {
            "P": field.P,
            "rot": field.rot,
            "moments": field._moments,
            "sigma0": field._sigma0,
            "beta": field._beta,
            "g": field.g,
            "rate": field._neg_rate,
            "stiffness": field._stiffness_of(2),
        }
        for name, value in want.items():
            assert got[name].tobytes() == value.tobytes(), name
