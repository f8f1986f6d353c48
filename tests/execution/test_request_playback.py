"""Playing a request with its modalities; the pivot check judged against the plant's own angle."""

from __future__ import annotations

import numpy as np

from runner.backends.sim.plugin import simulated_cell
from runner.execution.job_executor import JobExecutor
from runner.execution.product_stager import ProductStager
from runner.execution.task_run import job_obstacles
from runner.planning.segment import PIVOTING
from runner.robot import Robot


def test_the_hanging_error_agrees_with_the_tilt_the_simulator_shows(pivoting, registry) -> None:
    """P_A hangs from its front grasp above the CoM, so hanging means upright: the angle the check
    infers from τ_n and f_t is compared with the held product's true tilt (the scene's pose of it)."""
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
    true_tilt = float(np.arccos(np.clip(T[2, 2], -1.0, 1.0)))
    estimated = outcome.metrics["pivots"][0]["angle_error"]
    assert abs(time - pivot_end) < 0.05
    assert abs(estimated - true_tilt) < 0.05, (estimated, true_tilt)
