"""Joint rates for a camera twist that respect the joint limits (the 7-joint arm's redundancy)."""

from __future__ import annotations

import numpy as np

from skills.servo.frame_velocity import dls_joint_velocity, frame_jacobian, limited_joint_velocity


def test_a_joint_at_its_limit_is_left_out_and_the_others_still_make_the_twist(robot):
    q = np.array([0.3, 0.8, -0.4, -1.5, robot.upper[4] - 0.021, 1.0, 0.2])  # joint 5 at its limit
    J = frame_jacobian(robot, q, "camera_optical_frame")
    twist = np.array([0.02, -0.01, 0.015, 0.05, 0.1, -0.05])
    free = dls_joint_velocity(J, twist)
    dt = 0.05
    limited = limited_joint_velocity(J, twist, q, robot.lower, robot.upper, dt)
    assert q[4] + free[4] * dt > robot.upper[4] - 0.02  # unconstrained, joint 5 would go on
    assert limited[4] == 0.0
    assert np.all(q + limited * dt <= robot.upper - 0.02 + 1e-12)
    assert np.allclose(J @ limited, twist, atol=1e-4)


def test_away_from_the_limits_it_is_plain_damped_least_squares(robot):
    q = np.array([0.0, 0.35, 0.0, -1.45, 0.0, 1.2, 0.0])
    J = frame_jacobian(robot, q, "camera_optical_frame")
    twist = np.array([0.01, 0.0, 0.0, 0.0, 0.0, 0.1])
    assert np.array_equal(
        limited_joint_velocity(J, twist, q, robot.lower, robot.upper, 1 / 30),
        dls_joint_velocity(J, twist),
    )
