import math

import pytest

from skills.contact.slider_friction import max_dry_torque, sigma1, slip_output, torque_about_cor
from skills.contact.viscous_limit_surface import dry_wrench, friction_wrench, viscous_wrench


def test_viscous_torque_about_cor_is_minus_sigma1_omega_eq_3_13(params):
    for c_tilde in (-3.0, 0.0, 0.4, 12.0):
        f_n, omega = 6.0, 0.7
        c = c_tilde * params.radius(f_n)
        f_v, tau_v = viscous_wrench(c, omega, f_n, params)
        assert torque_about_cor(f_v, tau_v, c) == pytest.approx(
            -sigma1(f_n, c_tilde, params) * omega
        )


def test_g_is_the_ls_wrench_transferred_to_the_cor_eq_3_15(params, ls):
    for c_tilde in (-5.0, -0.3, 0.0, 0.8, 30.0):
        for omega in (-1.0, 1.0):
            f_n = 4.0
            w = dry_wrench(c_tilde, omega, f_n, params, ls)
            y = slip_output(w.f_t, w.tau_n, c_tilde, f_n, params)
            assert y == pytest.approx(
                math.copysign(max_dry_torque(f_n, c_tilde, params, ls), omega)
            )


def test_g_limits_and_two_fingers(params, ls):
    f_n = 5.0
    assert max_dry_torque(f_n, 0.0, params, ls) == pytest.approx(params.tau_max(f_n))
    assert max_dry_torque(f_n, 0.3, params, ls, fingers=2) == pytest.approx(
        2 * max_dry_torque(f_n, 0.3, params, ls)
    )
    assert sigma1(f_n, 0.3, params, fingers=2) == pytest.approx(2 * sigma1(f_n, 0.3, params))


def test_normalized_viscous_ls_matches_the_dimensional_one_eqs_2_71_2_74(params, ls):
    from skills.contact.viscous_limit_surface import normalized_friction_wrench

    for f_n in (0.8, 6.0):
        for c_tilde, omega in ((0.7, -0.3), (-4.0, 2.0)):
            w = friction_wrench(c_tilde, omega, f_n, params, ls)
            n = normalized_friction_wrench(c_tilde, omega, f_n, params, ls)
            assert n.f_t == pytest.approx(w.f_t / params.ft_max(f_n))
            assert n.tau_n == pytest.approx(w.tau_n / params.tau_max(f_n))
