import numpy as np
import pytest

from skills.contact.two_fingers import combine_fingers


def test_symmetric_fingers_double_the_single_wrench_b6_b8():
    force, torque = np.array([0.3, 0.4, 5.0]), np.array([0.0, 0.0, 0.01])
    grasp = combine_fingers(force, torque, force * [1, 1, -1], torque)
    assert grasp.f_t == pytest.approx(1.0) and grasp.tau_n == pytest.approx(0.02)
    assert grasp.f_n == pytest.approx(10.0)  # |f_n1| + |f_n2| (B.8), opposite signs
    one = grasp.per_finger()
    assert (one.f_t, one.tau_n, one.f_n) == pytest.approx((0.5, 0.01, 5.0))


def test_cor_lies_on_the_contact_x_axis_perpendicular_to_the_tangential_force():
    grasp = combine_fingers(
        np.array([1.0, 1.0, 4.0]), np.zeros(3), np.array([0.0, 0.0, -4.0]), np.zeros(3)
    )
    p_c = grasp.cor_position(0.01)
    assert np.dot(p_c[:2], grasp.t_hat) == pytest.approx(0.0, abs=1e-15)
    assert np.linalg.norm(p_c) == pytest.approx(0.01)
    # contact frame is right-handed: x = y x z
    assert np.cross(np.append(grasp.t_hat, 0.0), [0, 0, 1]) @ p_c > 0


def test_no_tangential_load_keeps_a_defined_direction():
    grasp = combine_fingers(np.array([0, 0, 3.0]), np.zeros(3), np.array([0, 0, -3.0]), np.zeros(3))
    assert grasp.f_t == 0.0 and grasp.t_hat == (0.0, 1.0)
