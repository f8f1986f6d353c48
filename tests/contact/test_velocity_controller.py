import pytest

from skills.contact.exceptions import ContactModelError
from skills.contact.velocity_controller import (
    VelocityControlConfig,
    VelocityController,
    c_omega_coefficients,
    linearized_slip_dynamics,
    load_sign,
)

from .harness import SliderPlant


def trapezoid(t, peak, t_on=1.0, ramp=1.0, t_off=6.0):
    if t < t_on:
        return 0.0
    if t < t_off:
        return peak * min((t - t_on) / ramp, 1.0)
    return peak * max(0.0, 1.0 - (t - t_off) / ramp)


@pytest.mark.parametrize("s_u", [-1.0, 1.0])
def test_tracks_a_trapezoidal_slip_velocity_section_3_7_1(params, ls, s_u):
    """Closed loop on the slider model with the table 3.2 gains; both signs of the load."""
    plant = SliderPlant(params, ls, c_tilde=0.1, u=s_u * 0.015)
    ctrl = VelocityController(s_u)
    ctrl.start(plant.estimate())
    dt, errors, after = 1e-3, [], []
    for i in range(int(10.0 / dt)):
        t = i * dt
        omega_d = trapezoid(t, s_u * 0.2)
        command = ctrl.step(dt, omega_d, plant.estimate())
        omega = plant.step(dt, command.f_n).omega
        if 5.0 <= t < 6.0:
            errors.append(abs(omega - omega_d))
        if t >= 9.0:
            after.append(abs(omega))
    assert max(errors) < 0.02  # 10 % of the plateau
    assert max(after) < 5e-3


def test_k_c_sign_follows_s_u(params):
    cfg = VelocityControlConfig()
    assert c_omega_coefficients(cfg, -1.0)[0][-1] == cfg.k_c
    assert c_omega_coefficients(cfg, 1.0)[0][-1] == -cfg.k_c


def test_desired_velocity_against_the_load_is_reported_and_not_tracked(params, ls):
    plant = SliderPlant(params, ls, c_tilde=0.1, u=-0.015)
    ctrl = VelocityController(-1.0)
    ctrl.start(plant.estimate())
    command = ctrl.step(1e-3, +0.3, plant.estimate())
    assert not command.feasibility.feasible and command.omega_d == 0.0
    assert "against the load" in command.feasibility.reason


def test_cor_far_from_the_grasp_point_is_reported(params, ls):
    plant = SliderPlant(params, ls, c_tilde=2.5, u=-0.015)
    ctrl = VelocityController(-1.0)
    ctrl.start(plant.estimate())
    command = ctrl.step(1e-3, -0.1, plant.estimate())
    assert not command.feasibility.feasible and command.omega_d == -0.1


def test_linearisation_more_force_slows_the_slip(params):
    """(3.59): d f_omega / d f_n opposes the load direction; viscous term is damping."""
    a, b = linearized_slip_dynamics(5.0, params, 1.1e-3, s_u=-1.0)
    assert a < 0 and b > 0
    assert linearized_slip_dynamics(5.0, params, 1.1e-3, s_u=1.0)[1] == pytest.approx(-b)


def test_invalid_s_u_raises():
    with pytest.raises(ContactModelError):
        VelocityController(0.0)


def test_load_sign_comes_from_the_measured_generalised_friction(params, ls):
    estimate = SliderPlant(params, ls, c_tilde=0.1, u=-0.015).estimate()
    assert load_sign(estimate._replace(y=-0.01)) == -1.0
    assert load_sign(estimate._replace(y=0.01)) == 1.0
