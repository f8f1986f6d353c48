"""Observer (3.32)-(3.33) fed by wrenches of the forward LS (reference integration + viscous
closed form). The plant here is the thesis' own friction model, so these tests prove the
code (CoR inversion + observer), not the physics."""

import math

import pytest

from skills.contact.slip_observer import SlipObserver, WrenchMeasurement
from skills.contact.viscous_limit_surface import viscous_wrench

from .conftest import EXACT
from .test_cor_solver import reference_dry


def sliding_wrench(c_tilde, omega, f_n, params, ls):
    f_d, tau_d = reference_dry(c_tilde, omega, f_n, params, ls)
    f_v, tau_v = viscous_wrench(c_tilde * params.radius(f_n), omega, f_n, params)
    return WrenchMeasurement(f_d + f_v, tau_d + tau_v, f_n)


@pytest.mark.parametrize("c_tilde,omega", [(0.4, 2.0), (-0.2, -0.7), (3.0, 0.5), (0.0, -1.5)])
def test_observer_converges_to_the_sliding_velocity_eq_3_38(params, ls, c_tilde, omega):
    observer = SlipObserver(params, ls, cor_config=EXACT)
    measurement = sliding_wrench(c_tilde, omega, 5.0, params, ls)
    for _ in range(1000):
        out = observer.step(1e-3, measurement)
    assert out.omega_hat == pytest.approx(omega, rel=1e-3)
    assert out.zeta_hat == pytest.approx(math.copysign(out.g, omega) / observer.sigma0, rel=1e-3)
    assert out.c_tilde == pytest.approx(c_tilde, rel=1e-3, abs=1e-9)


def test_observer_reports_no_slip_inside_the_limit_surface(params, ls):
    """A wrench that the grasp can hold (f_n > f_nLS) gives omega_hat -> 0 (Theorem 3.1)."""
    observer = SlipObserver(params, ls)
    f_t, tau_n = reference_dry(0.5, 1.0, 3.0, params, ls)
    for _ in range(2000):
        out = observer.step(1e-3, WrenchMeasurement(f_t, tau_n, 6.0))
    assert abs(out.omega_hat) < 1e-3
    assert abs(out.y) < out.g


def test_observer_follows_a_slip_onset_and_stop(params, ls):
    """Held, then sliding at -1 rad/s, then held again: omega_hat follows within 50 ms."""
    observer = SlipObserver(params, ls, cor_config=EXACT)
    held = reference_dry(0.3, 1.0, 4.0, params, ls)
    phases = [
        (WrenchMeasurement(*held, 6.0), 0.0),
        (sliding_wrench(0.3, -1.0, 4.0, params, ls), -1.0),
        (WrenchMeasurement(*held, 6.0), 0.0),
    ]
    for measurement, omega in phases:
        for _ in range(300):
            out = observer.step(1e-3, measurement)
        assert out.omega_hat == pytest.approx(omega, abs=1e-2)


def test_two_fingers_double_g(params, ls):
    one = SlipObserver(params, ls).step(1e-3, WrenchMeasurement(0.3, 0.004, 5.0))
    two = SlipObserver(params, ls, fingers=2).step(1e-3, WrenchMeasurement(0.3, 0.004, 5.0))
    assert two.g == pytest.approx(2 * one.g) and two.y == pytest.approx(2 * one.y)
