import pytest

from skills.contact.exceptions import ContactModelError
from skills.contact.slipping_avoidance_controller import (
    THESIS_GAINS,
    SlippingAvoidanceConfig,
    SlippingAvoidanceController,
    deployed_gains,
)

from .harness import SliderPlant


def _estimate(plant, omega=None):
    e = plant.estimate()
    return e if omega is None else e._replace(omega_hat=omega)


def test_static_contribution_is_k_s_f_nls_and_dynamic_vanishes_without_slip(params, ls):
    """(3.49)-(3.51): with omega_hat = 0 only k_s f_nLS remains."""
    plant = SliderPlant(params, ls, c_tilde=0.2, u=0.02)
    ctrl = SlippingAvoidanceController()
    command = ctrl.step(1e-3, plant.estimate())
    assert command.f_dynamic == 0.0
    assert command.f_n == pytest.approx(1.1 * plant.f_nls())


def test_dynamic_contribution_reacts_to_slip_with_gain_k_d_then_k_d_z_over_p(params, ls):
    ctrl = SlippingAvoidanceController(SlippingAvoidanceConfig(f_max=1e3, dynamic_max=1e3))
    plant = SliderPlant(params, ls, c_tilde=0.2, u=0.0)
    first = ctrl.step(1e-3, _estimate(plant, -0.01)).f_dynamic
    assert first == pytest.approx(10.0 * 0.01, rel=0.15)
    for _ in range(3000):
        last = ctrl.step(1e-3, _estimate(plant, -0.01)).f_dynamic
    assert last == pytest.approx(10.0 * 250.0 / 7.0 * 0.01, rel=1e-3)


def test_command_respects_force_limits(params, ls):
    cfg = SlippingAvoidanceConfig(f_min=1.0, f_max=4.0)
    ctrl = SlippingAvoidanceController(cfg)
    small = SliderPlant(params, ls, c_tilde=0.2, u=1e-5)
    large = SliderPlant(params, ls, c_tilde=0.2, u=0.2)
    assert ctrl.step(1e-3, small.estimate()).f_n == 1.0
    assert ctrl.step(1e-3, large.estimate()).f_n == 4.0


def test_sudden_load_is_stopped_with_less_rotation_than_static_only(params, ls):
    """Section 3.5.1 in the model: the load triples at t = 0 while the gripper lags (50 ms).

    The dynamic term (3.51) must cut the slip angle (by > 10 %; most of it happens before
    the lagging force arrives) compared with k_s f_nLS alone.
    """

    def slip_angle(config):
        plant = SliderPlant(params, ls, c_tilde=0.2, u=0.01)
        ctrl = SlippingAvoidanceController(config)
        f_applied = ctrl.step(1e-3, plant.estimate()).f_n
        plant.u = 0.03
        for _ in range(1500):
            command = ctrl.step(1e-3, plant.estimate()).f_n
            f_applied += (command - f_applied) * 1e-3 / 0.05  # first-order force loop
            plant.step(1e-3, f_applied)
        return abs(plant.theta), abs(plant.slider.state.omega)

    with_dynamic, omega_end = slip_angle(SlippingAvoidanceConfig())
    static_only, _ = slip_angle(SlippingAvoidanceConfig(k_d=0.0))
    assert with_dynamic < 0.9 * static_only
    assert omega_end < 1e-2


def test_invalid_gains_raise():
    with pytest.raises(ContactModelError):
        SlippingAvoidanceConfig(z_d=5.0, p_d=7.0)


def test_the_deployed_filter_is_p_plus_a_first_order_low_pass_written_as_3_52():
    """FACTS: |p ω̂ + F(s) ω̂|, p 13, F of DC gain 35 and corner 1.43 rad/s, is k_d (s+z_d)/(s+p_d)."""
    gains = deployed_gains()
    for w in (0.0, 0.3, 1.43, 7.0, 100.0, 1e4):
        s = 1j * w
        deployed = 13.0 + 35.0 / (1.0 + s / 1.43)
        assert gains.k_d * (s + gains.z_d) / (s + gains.p_d) == pytest.approx(deployed, rel=1e-12)
    assert gains.k_d * gains.z_d / gains.p_d == pytest.approx(
        48.0
    )  # DC gain; the thesis' is 10*250/7
    assert THESIS_GAINS.k_d * THESIS_GAINS.z_d / THESIS_GAINS.p_d == pytest.approx(357.1, abs=0.1)
    SlippingAvoidanceConfig(k_d=gains.k_d, z_d=gains.z_d, p_d=gains.p_d)  # a valid (3.52) filter


def test_the_deployed_filter_needs_positive_parameters():
    with pytest.raises(ContactModelError):
        deployed_gains(p=0.0)
