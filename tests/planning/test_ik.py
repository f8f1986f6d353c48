"""IK (DLS) with the limit-margin task of a redundant arm: the pose is kept, the joints move off their limits."""

from __future__ import annotations

import numpy as np
import pytest

from runner.planning.ik import MARGIN_IK, IKSettings, joint_margin, limit_push, solve_ik
from runner.robot import Robot
from tests.shipped import shipped_robot

# A front grasp on the left of the tray as plain DLS found it: joint 5 is 0.06 rad off its limit.
NEAR_LIMIT = np.array([-0.29, 1.14, 0.23, -1.42, 2.91, 0.95, -0.07])


@pytest.fixture(scope="module")
def robot() -> Robot:
    return shipped_robot()


def test_the_push_is_zero_mid_range_and_points_away_from_a_near_limit() -> None:
    lower, upper = np.full(3, -2.0), np.full(3, 2.0)
    push = limit_push(np.array([0.0, 1.9, -1.8]), lower, upper, zone=0.5)
    assert push[0] == 0.0
    assert push[1] == pytest.approx(-0.4) and push[2] == pytest.approx(0.3)


def test_the_margin_names_the_joint_closest_to_a_limit(robot) -> None:
    m = joint_margin(NEAR_LIMIT, robot.lower, robot.upper)
    assert m.joint == 4 and m.margin == pytest.approx(robot.upper[4] - 2.91)


def test_the_limit_task_keeps_the_pose_and_moves_the_self_motion_off_the_limit(robot) -> None:
    arm = robot.index.arm
    T = robot.T_world_grasp(NEAR_LIMIT)
    seed = robot.full_q(NEAR_LIMIT)
    plain = solve_ik(robot, robot.grasp_frame, T, seed, arm)
    kept = solve_ik(robot, robot.grasp_frame, T, seed, arm, MARGIN_IK)
    assert plain is not None and kept is not None
    assert np.allclose(robot.T_world_grasp(kept[arm]), T, atol=1e-3)
    before = joint_margin(plain[arm], robot.lower, robot.upper).margin
    after = joint_margin(kept[arm], robot.lower, robot.upper).margin
    assert before < 0.07 and after > before + 0.1


def test_six_active_joints_have_no_self_motion_so_the_limit_task_stays_off(robot) -> None:
    active = robot.index.arm[:6]
    q = robot.full_q(NEAR_LIMIT)
    T = robot.frame_pose(q, "iiwa_link_6")
    settings = IKSettings(limit_zone=0.5, limit_gain=0.5)
    a = solve_ik(robot, "iiwa_link_6", T, q, active)
    b = solve_ik(robot, "iiwa_link_6", T, q, active, settings)
    assert a is not None and b is not None and np.allclose(a, b)
