"""The arm's reach: a sphere about the shoulder that no configuration within the limits leaves."""

from __future__ import annotations

import numpy as np
import pytest

from runner.planning.reach import arm_reach, wrist_reach
from runner.robot import PIVOT_FRAME, Robot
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


def test_no_configuration_takes_the_wrist_centre_beyond_its_reach_and_straight_reaches_it(robot):
    reach = wrist_reach(robot)
    rng = np.random.default_rng(4)
    arms = rng.uniform(robot.lower, robot.upper, (500, 7))
    assert max(reach.distance(robot.T_world_grasp(q)) for q in arms) <= reach.radius + 1e-9
    assert reach.distance(robot.T_world_grasp(np.zeros(7))) == pytest.approx(reach.radius)
    assert reach.radius < arm_reach(robot, robot.grasp_frame).radius


def test_the_pivot_distance_is_the_nearest_the_wrist_centre_gets_over_every_virtual_angle(robot):
    reach = wrist_reach(robot)
    rng = np.random.default_rng(5)
    for _ in range(20):
        q = robot.full_q(rng.uniform(robot.lower, robot.upper), rng.uniform(-np.pi, np.pi))
        T_pivot = robot.frame_pose(q, PIVOT_FRAME)
        thetas = np.linspace(-np.pi, np.pi, 721)
        sampled = min(reach.distance(reach.grasp_pose(T_pivot, t)) for t in thetas)
        assert reach.pivot_distance(T_pivot) <= sampled + 1e-12
        assert reach.pivot_distance(T_pivot) == pytest.approx(sampled, abs=1e-3)
