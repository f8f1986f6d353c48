"""The simulator behind the Backend protocol: deterministic given a seed, drops reported, arm tracked."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from runner.api.backend import Backend
from runner.api.observations import FINGERS, pad_wrench_on_object
from runner.backends.sim.sim_backend import SimBackend

ROOT = Path(__file__).resolve().parents[2]


def holding(configs, f_n: float, seed: int = 0) -> SimBackend:
    cell, product = configs
    backend = SimBackend.from_cell(cell, seed=seed)
    backend.attach_object(product, product.grasp("front").pose.matrix(), f_n=f_n)
    return backend


def test_the_simulator_is_a_backend(configs) -> None:
    assert isinstance(holding(configs, 8.0), Backend)


def test_same_seed_same_run_other_seed_other_noise(configs) -> None:
    """Every run can be replayed: identical commands and seed give identical samples."""
    runs = []
    for seed in (7, 7, 8):
        backend = holding(configs, 6.0, seed)
        backend.command_joint_positions(np.asarray(configs[0].robot.home) + 0.1)
        backend.advance(0.3)
        runs.append((backend.finger_wrench("left").force.copy(), backend.sim.object.theta))
    assert np.array_equal(runs[0][0], runs[1][0]) and runs[0][1] == runs[1][1]
    assert not np.array_equal(runs[0][0], runs[2][0])


def test_an_object_held_with_too_little_force_is_dropped_and_reported(configs) -> None:
    backend = holding(configs, 6.0)
    backend.advance(0.2)
    backend.command_grasp_force(0.05)
    backend.advance(2.0)
    drops = [e for e in backend.events() if e.kind == "drop"]
    assert len(drops) == 1
    assert drops[0].cause in ("grasp_force_too_low", "left_pads")
    assert 0.2 < drops[0].time < 2.2


def ideal_sensor(cell):
    """The cell with its sensors' calibration error zeroed (noise and drift kept)."""
    ideal = cell.sim.tactile.model_copy(
        update={
            "force_gain": 1.0,
            "torque_gain": 1.0,
            "cross_talk": 0.0,
            "origin_offset": [0.0] * 3,
        }
    )
    return cell.model_copy(update={"sim": cell.sim.model_copy(update={"tactile": ideal})})


def weight_reading(cell, product, f_n: float) -> tuple[np.ndarray, np.ndarray]:
    """Both pads' friction read by the sensors, and the product's true weight, in G [N] (2,)."""
    backend = SimBackend.from_cell(cell)
    backend.attach_object(product, product.grasp("front").pose.matrix(), f_n=f_n)
    backend.advance(0.5)
    total = sum(
        pad_wrench_on_object(backend.finger_wrench(f), backend.T_grasp_finger(f))[0]
        for f in FINGERS
    )
    weight = backend.sim.motion.R_world_grasp.T @ np.array([0.0, 0.0, product.sim.mass * 9.81])
    return total[:2], weight[:2]


def test_the_fingers_measure_the_weight_of_the_held_product(configs) -> None:
    """Friction from both pads, in the grasp frame, carries m g (B.6), up to sensor noise."""
    cell, product = configs
    measured, weight = weight_reading(ideal_sensor(cell), product, 9.0)
    assert np.allclose(measured, weight, atol=0.1)


def test_the_true_sensor_reads_the_weight_through_its_cross_talk(configs) -> None:
    """The cell's sim block states 1 % cross-talk: 9 N of grip leaks ~0.09 N per finger into the
    tangential axes, more than the noise, so the reading is off the weight by about that."""
    cell, product = configs
    measured, weight = weight_reading(cell, product, 9.0)
    leak = cell.sim.tactile.cross_talk * 9.0
    error = float(np.abs(measured - weight).max())
    assert 0.5 * leak < error < 4.0 * leak


def test_the_arm_tracks_a_set_point_within_its_limits(configs) -> None:
    cell, _ = configs
    backend = SimBackend.from_cell(cell)
    target = np.asarray(cell.robot.home) + np.array([0.2, -0.1, 0.1, 0.2, 0.0, -0.2, 10.0])
    backend.command_joint_positions(target)
    backend.advance(3.0)
    q = backend.joint_state().position
    limit = backend.sim.arm.upper[6]
    assert np.allclose(q[:6], target[:6], atol=1e-3)
    assert q[6] == pytest.approx(limit)  # joint 7 clipped at its URDF limit


def test_grasp_frame_acceleration_matches_finite_differences(configs) -> None:
    """Pinocchio's classical acceleration of the grasp frame = d/dt of its velocity (what loads the object)."""
    cell, _ = configs
    backend = SimBackend.from_cell(cell)
    arm = backend.sim.arm
    backend.command_joint_positions(np.asarray(cell.robot.home) + 0.3)
    positions, accelerations = [], []
    for _ in range(3):
        backend.advance(0.004)  # one arm update (every 4 plant steps of 1 ms)
        positions.append(arm.T_world_frame("grasp_frame")[:3, 3])
        accelerations.append(arm.grasp_motion().a_world)
    dt = 0.004
    a_fd = (positions[2] - 2 * positions[1] + positions[0]) / dt**2
    a_model = accelerations[2]  # semi-implicit Euler: q3 - 2 q2 + q1 = dt^2 a3
    assert np.linalg.norm(a_fd - a_model) < 0.05 * np.linalg.norm(a_model)


def test_the_camera_delivers_frames_at_its_own_rate(configs) -> None:
    cell, _ = configs
    backend = SimBackend.from_cell(cell)
    first = backend.rgbd()
    backend.advance(0.01)
    assert backend.rgbd() is first  # still the same 30 Hz frame
    backend.advance(0.03)
    second = backend.rgbd()
    assert second.timestamp == pytest.approx(1.0 / 30.0)
    assert second.rgb.shape == (cell.camera.height, cell.camera.width, 3)
    assert second.intrinsics.fx == cell.camera.fx


def test_looking_at_the_camera_does_not_change_the_tactile_noise(configs) -> None:
    readings = []
    for look in (False, True):
        backend = holding(configs, 6.0, seed=3)
        for _ in range(5):
            backend.advance(0.034)
            if look:
                backend.rgbd()
        readings.append(backend.finger_wrench("right").force.copy())
    assert np.array_equal(readings[0], readings[1])


def test_a_drop_is_stamped_on_the_backend_clock_not_the_objects(configs) -> None:
    """The held object's own clock starts at the pick; the event must be comparable with backend.time()."""
    cell, product = configs
    backend = SimBackend.from_cell(cell, seed=0)
    backend.advance(5.0)  # longer than the object can be held below: its own clock cannot reach 5.2
    backend.attach_object(product, product.grasp("front").pose.matrix(), f_n=6.0)
    backend.advance(0.2)
    backend.command_grasp_force(0.05)
    backend.advance(2.0)
    drop = next(e for e in backend.events() if e.kind == "drop")
    assert 5.2 < drop.time <= backend.time()


def test_the_plant_reads_the_sim_truth_never_the_controllers_pad_belief(configs) -> None:
    """Two cells that differ only in `pad:` and `tactile:` (beliefs) run the same plant; a
    different `sim.pad` is another plant."""
    cell, product = configs
    believed = cell.model_copy(
        update={
            "pad": cell.pad.model_copy(update={"delta": 0.009, "k": 2.0, "sigma0": 5.0}),
            "tactile": cell.tactile.model_copy(update={"force_noise": 0.5}),
        }
    )
    softer = cell.sim.model_copy(update={"pad": cell.sim.pad.model_copy(update={"k": 2.0})})
    readings = []
    for variant in (cell, believed, cell.model_copy(update={"sim": softer})):
        backend = SimBackend.from_cell(variant, seed=3)
        backend.attach_object(product, product.grasp("front").pose.matrix(), f_n=6.0)
        backend.advance(0.2)
        readings.append(backend.finger_wrench("left").force.copy())
    assert np.array_equal(readings[0], readings[1])
    assert not np.array_equal(readings[0], readings[2])
