"""The arm's reach: a sphere about the shoulder that no configuration within the limits leaves."""

from __future__ import annotations

import numpy as np
import pytest

from runner.planning.reach import arm_reach
from runner.robot import Robot
from tests.shipped import shipped_robot


@pytest.fixture(scope="module")
def robot() -> Robot:
    return shipped_robot()


def test_the_shoulder_is_the_iiwa_second_joint_on_the_first_axis(robot):
    reach = arm_reach(robot, robot.grasp_frame)
    assert reach.shoulder == "iiwa_joint_2"
    assert np.allclose(reach.centre, [0.0, 0.0, 0.34], atol=1e-6)


def test_no_configuration_puts_the_grasp_frame_beyond_the_reach_and_some_come_close(robot):
    reach = arm_reach(robot, robot.grasp_frame)
    rng = np.random.default_rng(3)
    arms = rng.uniform(robot.lower, robot.upper, (500, 7))
    assert max(reach.distance(robot.T_world_grasp(q)) for q in arms) <= reach.radius + 1e-9
    straight_up = robot.T_world_grasp(np.zeros(7))
    assert reach.distance(straight_up) == pytest.approx(reach.radius)
