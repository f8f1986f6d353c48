"""The limits checked before a command is sent: a rounding past a limit is sent on it, more
is refused with the value and the limit."""

from __future__ import annotations

import numpy as np
import pytest

from runner.backends.ros2 import command_limits
from runner.backends.ros2.exceptions import LimitError

LIMITS = (np.array([-1.0, -2.0]), np.array([1.0, 2.0]))


def test_the_release_ramp_s_first_force_is_sent_on_the_limit():
    f0, t = 10.0, 184.28  # the held force on the 10 N limit, when the release began [s]
    rate, released = 20.0, 0.2  # the ramp's first value as skills/release.py computes it
    end = t + (f0 - released) / rate
    first = released + rate * (end - t)
    assert first > 10.0  # the rounding the shipped refill's jobs met
    assert command_limits.grasp_force(first, 10.0) == 10.0


def test_a_force_past_the_limit_is_refused():
    with pytest.raises(LimitError, match="grasp force") as error:
        command_limits.grasp_force(10.01, 10.0)
    assert error.value.value == 10.01
    with pytest.raises(LimitError):
        command_limits.grasp_force(float("nan"), 10.0)


def test_a_set_point_a_rounding_past_a_joint_limit_is_clipped_and_farther_refused():
    q = command_limits.arm_set_point(np.array([1.0005, 0.0]), LIMITS)
    assert q[0] == 1.0
    with pytest.raises(LimitError, match="arm set-point"):
        command_limits.arm_set_point(np.array([1.1, 0.0]), LIMITS)


def test_a_set_point_far_from_the_measured_arm_is_refused():
    with pytest.raises(LimitError, match="step"):
        command_limits.step(np.array([0.6, 0.0]), np.zeros(2), 0.5)


def test_a_finger_speed_over_the_wsg50_s_is_refused():
    assert command_limits.finger_speed(-0.02) == -0.02
    with pytest.raises(LimitError, match="finger speed"):
        command_limits.finger_speed(0.5)
