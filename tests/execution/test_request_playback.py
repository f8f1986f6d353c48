"""Playing a request with its modalities; the pivot check judged against the plant's own angle."""

from __future__ import annotations

import numpy as np

from runner.backends.sim.plugin import simulated_cell
from runner.execution.job_executor import JobExecutor
from runner.execution.job_sequence import job_obstacles
from runner.execution.product_stager import ProductStager
from runner.planning.segment import PIVOTING
from runner.robot import Robot


def com_angle_off_vertical(T_world_object: np.ndarray, product, grasp: str) -> float:
    """Angle [rad] of the line grasp point -> true CoM off the downward vertical, in the pad plane."""
    T_object_grasp = product.grasp(grasp).pose.matrix()
    T_world_grasp = T_world_object @ T_object_grasp
    com = T_world_object[:3, :3] @ np.asarray(product.sim.com) + T_world_object[:3, 3]
    v = com - T_world_grasp[:3, 3]
    axis = T_world_grasp[:3, 2]
    v -= (v @ axis) * axis  # out of the pad plane: no torque about the grasp axis
    return float(np.arccos(np.clip(-v[2] / np.linalg.norm(v), -1.0, 1.0)))


def test_the_hanging_error_agrees_with_the_tilt_the_simulator_shows(pivoting, registry) -> None:
    """P_A hangs from its front grasp above the CoM: the angle the check infers from τ_n and f_t is
    the CoM's off the vertical through the grasp, compared with the simulator's truth of it (the
    held product's pose and true CoM). The box itself hangs tilted by its true CoM's offset off
    the line the planner believes (3 mm over 37 mm, ~0.08 rad): the check cannot see that."""
    loaded, plan = pivoting
    backend = simulated_cell(loaded)
    executor = JobExecutor(
        backend, Robot.from_cell(loaded.cell), loaded, registry, stage_product=ProductStager(loaded)
    )
    outcome, trace = executor.run(plan.jobs[0], job_obstacles(loaded, plan)[0])
    assert outcome.success, outcome.line()
    _, modality = trace.signal("modality")
    t, _ = trace.signal("f_n")
    pivot_end = float(t[np.flatnonzero(modality == PIVOTING)[-1]])
    poses = [(time, T) for time, name, T, _ in trace.objects if name == "pa_right_bottom"]
    time, T = min(poses, key=lambda p: abs(p[0] - pivot_end))
    true_angle = com_angle_off_vertical(T, loaded.products["P_A"], outcome.grasp)
    estimated = outcome.metrics["pivots"][0]["angle_error"]
    assert abs(time - pivot_end) < 0.05
    assert abs(estimated - true_angle) < 0.05, (estimated, true_angle)
