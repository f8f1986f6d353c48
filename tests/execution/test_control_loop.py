"""The control loop's collision guard names what the commanded arm hits, in the user's words."""

from __future__ import annotations

import numpy as np
import pytest

from runner.backends.sim.plugin import simulated_cell
from runner.config.fixture import Box
from runner.execution.control_loop import ControlLoop
from runner.execution.exceptions import CollisionFailure
from runner.execution.execution_trace import ExecutionTrace
from runner.robot import Robot
from runner.world import World


def test_a_commanded_collision_names_the_link_and_the_fixture_it_hits(shipped):
    robot = Robot.from_cell(shipped.cell)
    backend = simulated_cell(shipped)
    loop = ControlLoop(backend, robot, 0.002, ExecutionTrace())
    T_grasp = robot.T_world_grasp(loop.command.q)
    T_box = np.eye(4)
    T_box[:3, 3] = T_grasp[:3, 3]  # a box where the hand is: a fixture the arm is inside
    loop.world = World(robot, [Box("blocker", T_box, np.full(3, 0.2), "the test's blocker box")])
    with pytest.raises(CollisionFailure) as failure:
        loop.check_collision()
    message = str(failure.value)
    assert "commanded configuration collides: the robot's link " in message
    assert "hits the test's blocker box" in message


def test_a_still_command_is_checked_again_once_the_world_changes(shipped):
    """The periodic check skips a configuration it passed only while the world is the same one."""
    robot = Robot.from_cell(shipped.cell)
    loop = ControlLoop(simulated_cell(shipped), robot, 0.002, ExecutionTrace())
    loop.world = World(robot, [])
    loop.hold(0.1)  # five periodic checks of the same still configuration pass
    T_box = np.eye(4)
    T_box[:3, 3] = robot.T_world_grasp(loop.command.q)[:3, 3]
    loop.world = World(robot, [Box("blocker", T_box, np.full(3, 0.2), "the test's blocker box")])
    with pytest.raises(CollisionFailure):
        loop.hold(0.1)
