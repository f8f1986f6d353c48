"""A failed return home is retried before the next job, whose R1 starts at home (4.5)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from runner.backends.sim.plugin import simulated_cell
from runner.config.fixture import Box
from runner.execution.execution_trace import ExecutionTrace
from runner.execution.job_executor import SETTLED, JobExecutor
from runner.execution.job_sequence import job_obstacles
from runner.execution.product_stager import ProductStager
from runner.robot import Robot

AWAY = np.array([0.5, 0.2, 0.0, -0.3, 0.0, 0.2, 0.0])  # [rad] off home, free of the cell


@pytest.fixture
def away(standing, registry):
    """(executor, loaded, plan) with the arm driven 0.5 rad off home by a planned path."""
    loaded, plan = standing
    backend = simulated_cell(loaded)
    robot = Robot.from_cell(loaded.cell)
    executor = JobExecutor(backend, robot, loaded, registry, stage_product=ProductStager(loaded))
    home = np.asarray(loaded.cell.robot.home, float)
    opening = loaded.cell.gripper.max_width / 2
    # go_home with the home moved: the same planned, timed and settled path, to AWAY.
    away_cell = loaded.cell.model_copy(
        update={"robot": loaded.cell.robot.model_copy(update={"home": list(home + AWAY)})}
    )
    homing = JobExecutor(backend, robot, dataclasses.replace(loaded, cell=away_cell), registry)
    homing.go_home(opening, job_obstacles(loaded, plan)[0], ExecutionTrace())
    return executor, loaded, plan


def no_grasp(plan):
    """The job's plan with no grasp chosen: it fails as no_plan right after the homing."""
    return dataclasses.replace(plan.jobs[0], chosen_grasp=None)


def test_a_job_after_a_failed_return_home_goes_home_before_it_starts(away):
    executor, loaded, plan = away
    executor.not_home = ("earlier", "forced by the test")
    outcome, _ = executor.run(no_grasp(plan), job_obstacles(loaded, plan)[0])
    assert outcome.failure == "no_plan", outcome.line()  # not not_home: the homing succeeded
    assert executor.not_home is None
    q = executor.backend.joint_state().position[: len(AWAY)]
    assert np.abs(q - np.asarray(loaded.cell.robot.home)).max() < SETTLED


def test_a_job_that_cannot_get_home_fails_naming_the_earlier_job(away):
    """A box where the hand stands at home: the second homing finds no path and says so."""
    executor, loaded, plan = away
    robot = executor.robot
    T_base_hand = robot.frame_pose(robot.full_q(np.asarray(loaded.cell.robot.home)), "iiwa_link_7")
    block = Box("block", T_base_hand, np.full(3, 0.05), "a block the test put at the home hand")
    executor.not_home = ("earlier", "forced by the test")
    outcome, _ = executor.run(no_grasp(plan), [*job_obstacles(loaded, plan)[0], block])
    assert outcome.failure == "not_home", outcome.line()
    assert outcome.details["job"] == "earlier"
    assert outcome.details["first_error"] == "forced by the test"
    assert "earlier" in outcome.message and not outcome.stages
