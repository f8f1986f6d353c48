import math

import pytest

from skills.contact.exceptions import ContactModelError
from skills.contact.pivoting_controller import (
    PivotingConfig,
    PivotingController,
    PivotingMode,
    pivoting_force,
)

from .harness import SliderPlant


def test_force_decays_exponentially_to_k_s_f_t_over_mu_eq_3_54(params, ls):
    plant = SliderPlant(params, ls, c_tilde=0.1, u=0.0, f_t=2.0)
    cfg = PivotingConfig(time_constant=0.4, reach_tolerance=1e-3)
    ctrl = PivotingController(params, cfg)
    ctrl.start(PivotingMode.OBJECT_PIVOTING, f_n_now=8.0)
    f_p = pivoting_force(2.0, params.mu, 1.1)
    for i in range(1, 301):
        command = ctrl.step(1e-3, plant.estimate())
        assert command.f_target == pytest.approx(f_p)
        assert command.f_n == pytest.approx(f_p + (8.0 - f_p) * math.exp(-i * 1e-3 / 0.4), rel=1e-9)


def test_object_pivoting_hands_back_to_slipping_avoidance_when_reached(params, ls):
    plant = SliderPlant(params, ls, c_tilde=0.1, u=0.0, f_t=2.0)
    ctrl = PivotingController(params, PivotingConfig(time_constant=0.05))
    ctrl.start(PivotingMode.OBJECT_PIVOTING, f_n_now=8.0)
    modes = [ctrl.step(1e-3, plant.estimate()).mode for _ in range(1000)]
    assert modes[0] is PivotingMode.OBJECT_PIVOTING
    assert modes[-1] is PivotingMode.SLIPPING_AVOIDANCE


def test_gripper_pivoting_holds_until_finish(params, ls):
    plant = SliderPlant(params, ls, c_tilde=0.1, u=0.0, f_t=3.0)
    ctrl = PivotingController(params, PivotingConfig(time_constant=0.01))
    ctrl.start(PivotingMode.GRIPPER_PIVOTING, f_n_now=6.0)
    for _ in range(2000):
        command = ctrl.step(1e-3, plant.estimate())
    assert command.mode is PivotingMode.GRIPPER_PIVOTING
    assert command.f_n == pytest.approx(pivoting_force(3.0, params.mu, 1.1))
    ctrl.finish()
    assert ctrl.step(1e-3, plant.estimate()).mode is PivotingMode.SLIPPING_AVOIDANCE


def test_feasibility_checks_of_section_3_6_are_reported(params, ls):
    ctrl = PivotingController(params)
    translating = SliderPlant(params, ls, c_tilde=3.0, u=0.0, f_t=2.0).estimate()
    ctrl.start(PivotingMode.OBJECT_PIVOTING, 5.0)
    verdict = ctrl.step(1e-3, translating).feasibility
    assert not verdict.feasible and "translate" in verdict.reason
    ctrl.start(PivotingMode.GRIPPER_PIVOTING, 5.0)
    swinging = translating._replace(tau_n=0.02)
    assert not ctrl.step(1e-3, swinging).feasibility.feasible
    assert ctrl.step(1e-3, swinging._replace(tau_n=0.001)).feasibility.feasible


def test_vertical_object_pivoting_in_the_model_turns_then_stops(params, ls):
    """A pendulum-like load u = -u0 sin(theta): the decay lets it swing towards theta = 0 and
    the handed-back slipping avoidance stops it (Section 3.6.1)."""
    u0, theta0 = 0.03, 0.6
    plant = SliderPlant(params, ls, c_tilde=0.1, u=-u0 * math.sin(theta0), f_t=0.5)
    plant.theta = theta0
    ctrl = PivotingController(params, PivotingConfig(time_constant=0.2))
    ctrl.start(PivotingMode.OBJECT_PIVOTING, f_n_now=1.5 * plant.f_nls())
    for _ in range(4000):
        plant.u = -u0 * math.sin(plant.theta)
        plant.step(1e-3, ctrl.step(1e-3, plant.estimate()).f_n)
    assert ctrl.mode is PivotingMode.SLIPPING_AVOIDANCE
    assert plant.theta < 0.5 * theta0
    assert abs(plant.slider.state.omega) < 1e-2


def test_start_needs_a_pivoting_mode(params):
    with pytest.raises(ContactModelError):
        PivotingController(params).start(PivotingMode.SLIPPING_AVOIDANCE, 3.0)


def test_gripper_pivoting_keeps_f_nP_from_its_first_sample_3_6_2(params, ls):
    """3.6.2 keeps the force at f_nP while the arm turns (4.1: f_n follows f_nGP): no decay from 9 N."""
    plant = SliderPlant(params, ls, c_tilde=0.1, u=0.0, f_t=1.5)
    ctrl = PivotingController(params, PivotingConfig(time_constant=0.5))
    ctrl.start(PivotingMode.GRIPPER_PIVOTING, f_n_now=9.0)
    command = ctrl.step(1e-3, plant.estimate())
    assert command.f_n == pytest.approx(pivoting_force(1.5, params.mu, 1.1)) and command.f_n < 5.0
