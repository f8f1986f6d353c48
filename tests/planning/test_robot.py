"""The robot description and the two kinematic models r_s and r_v (section 4.2)."""

from __future__ import annotations

import numpy as np
import pytest

from runner.robot import PIVOT_FRAME, Robot, T_world_object, hanging_angle
from tests.shipped import shipped_robot

DEG = np.pi / 180


@pytest.fixture(scope="module")
def robot() -> Robot:
    return shipped_robot()


def test_link_offsets_follow_the_iiwa7_data_sheet(robot):
    q = robot.full_q(np.zeros(7))
    z = lambda name: robot.frame_pose(q, name)[2, 3]  # noqa: E731
    assert z("iiwa_link_2") == pytest.approx(0.34)
    assert z("iiwa_link_4") == pytest.approx(0.74)
    assert z("iiwa_link_6") == pytest.approx(1.14)
    assert z("iiwa_link_ee") == pytest.approx(1.266)


def test_joint_limits_and_speeds_follow_the_data_sheet(robot):
    assert np.allclose(robot.upper / DEG, [170, 120, 170, 120, 170, 120, 175])
    assert np.allclose(robot.lower, -robot.upper)
    assert np.allclose(robot.velocity_limits / DEG, [98, 98, 100, 130, 140, 180, 180])


def test_grasp_z_axis_joins_the_pad_centres_and_x_points_to_the_fingertips(robot):
    q = robot.full_q(np.array([0.3, 0.5, -0.2, -1.2, 0.4, 0.9, 0.1]), opening=0.03)
    T = robot.frame_pose(q, robot.grasp_frame)
    left = robot.frame_pose(q, "wsg_fingertip_left")[:3, 3]
    right = robot.frame_pose(q, "wsg_fingertip_right")[:3, 3]
    assert np.allclose((left + right) / 2, T[:3, 3], atol=1e-9)
    assert np.allclose((left - right) / np.linalg.norm(left - right), T[:3, 2])
    flange = robot.frame_pose(q, "iiwa_link_ee")
    assert T[:3, 0] @ flange[:3, 2] == pytest.approx(1.0)


def test_camera_optical_frame_looks_along_the_approach(robot):
    q = robot.full_q(np.array([0.0, 0.4, 0.0, -1.0, 0.0, 0.8, 0.0]))
    camera = robot.frame_pose(q, "camera_optical_frame")
    grasp = robot.frame_pose(q, robot.grasp_frame)
    assert camera[:3, 2] @ grasp[:3, 0] == pytest.approx(1.0)


def test_augmented_model_has_one_more_joint_than_the_standard(robot):
    assert robot.augmented.nq == robot.standard.nq + 1
    assert all(robot.standard.existJointName(name) for name in robot.spec.arm_joints)


def test_virtual_joint_turns_about_the_grasp_axis_keeping_the_grasp_point(robot):
    arm = np.array([0.2, 0.6, 0.0, -1.1, 0.0, 0.7, 0.0])
    T0 = robot.frame_pose(robot.full_q(arm, 0.0), PIVOT_FRAME)
    T1 = robot.frame_pose(robot.full_q(arm, 0.7), PIVOT_FRAME)
    grasp = robot.frame_pose(robot.full_q(arm, 0.7), robot.grasp_frame)
    assert np.allclose(T1[:3, 3], T0[:3, 3])
    assert np.allclose(T1[:3, 2], grasp[:3, 2])
    assert np.arccos(np.clip(T0[:3, 0] @ T1[:3, 0], -1, 1)) == pytest.approx(0.7)


def test_hanging_angle_brings_the_centre_of_mass_straight_below_the_grasp_point(robot):
    """Minimiser of (4.1) for a horizontal grasp axis: the CoM direction becomes gravity."""
    rng = np.random.default_rng(3)
    T_grasp_object0 = np.eye(4)
    T_grasp_object0[:3, 3] = (
        0.0,
        -0.06,
        0.0,
    )  # CoM 6 cm off the grasp point, in the grasp x-y plane
    for _ in range(5):
        arm = rng.uniform(robot.lower, robot.upper) * 0.5
        T_wg = robot.T_world_grasp(arm)
        theta = hanging_angle(T_wg[:3, :3], T_grasp_object0[:3, 3])
        com = T_world_object(T_wg, theta, T_grasp_object0)[:3, 3] - T_wg[:3, 3]
        others = [T_world_object(T_wg, theta + d, T_grasp_object0)[2, 3] for d in (-0.2, 0.2)]
        assert com[2] + T_wg[2, 3] < min(others)
