"""Appendix B.2. The (f_n, rho), tau_nmax and rub samples are synthetic, drawn from the same
models the estimators invert (plus seeded noise): these tests prove the code, not the pad."""

import math

import numpy as np
import pytest

from runner.config.cell import PadConfig
from skills.contact.contact_params import ContactParams
from skills.contact.exceptions import ContactModelError
from skills.contact.identification import (
    fit_pressure_shape,
    fit_radius_model,
    fit_rub,
    fit_rub_sliding,
    fit_torque_scale,
    k_from_xi_nu,
    radius_from_penetration,
)
from skills.contact.pressure import xi_nu

DELTA, GAMMA = 0.004824, 0.2545
PAD_RADIUS = PadConfig().radius  # a cell's pad unless it says otherwise [m]


def test_delta_and_gamma_are_recovered_from_penetration_samples_b1():
    rng = np.random.default_rng(11)
    f_n = np.linspace(0.5, 20.0, 60)
    rho = DELTA * f_n**GAMMA
    delta_z = PAD_RADIUS - np.sqrt(PAD_RADIUS**2 - rho**2)  # inverse of (B.1)
    measured = radius_from_penetration(delta_z + rng.normal(0.0, 2e-6, delta_z.shape), PAD_RADIUS)
    fit = fit_radius_model(f_n, measured)
    assert fit.delta == pytest.approx(0.004824, rel=5e-3)
    assert fit.gamma == pytest.approx(0.2545, rel=5e-3)
    assert fit.rms < 1e-4


def test_k_range_of_b2():
    assert k_from_xi_nu(0.3036) == pytest.approx(2.478, abs=5e-3)
    assert k_from_xi_nu(0.3214) == pytest.approx(4.817, abs=5e-3)
    assert k_from_xi_nu(xi_nu(2.0)) == pytest.approx(2.0)
    with pytest.raises(ContactModelError):
        k_from_xi_nu(0.4)


def test_k_is_recovered_from_maximum_torques_b2():
    rng = np.random.default_rng(5)
    mu, f_n = 0.7, np.linspace(2.0, 10.0, 30)
    tau_max = 2 * mu * xi_nu(4.0) * DELTA * f_n ** (GAMMA + 1)
    fit = fit_pressure_shape(tau_max * (1 + rng.normal(0, 0.005, f_n.shape)), f_n, mu, DELTA, GAMMA)
    assert fit.k == pytest.approx(4.0, rel=0.1)
    assert fit.k_low < 4.0 < fit.k_high


def test_mu_and_beta_are_recovered_from_a_translational_rub_b3_b5():
    rng = np.random.default_rng(9)
    mu, beta = 0.61, 4.4e5
    f_n = rng.uniform(2.0, 8.0, 200)
    v_t = np.where(np.arange(200) < 40, 0.0, rng.uniform(0.005, 0.05, 200))
    f_t = mu * f_n + beta * math.pi * (DELTA * f_n**GAMMA) ** 2 * v_t  # (B.3)
    fit = fit_rub(f_t + rng.normal(0, 1e-3, 200), f_n, v_t, DELTA, GAMMA)
    assert fit.mu == pytest.approx(mu, rel=2e-3)
    assert fit.beta_A == pytest.approx(beta, rel=2e-2)


def test_mu_is_the_intercept_of_b3_over_sliding_at_several_speeds():
    """No rest samples: (B.3) fitted over 4 speeds gives mu at v_t = 0 and beta_A as the slope; one
    speed cannot separate them and is refused."""
    rng = np.random.default_rng(4)
    mu, beta = 0.66, 3.8e5
    f_n = rng.uniform(4.5, 5.5, 400)
    v_t = np.repeat([0.01, 0.02, 0.035, 0.05], 100)
    f_t = mu * f_n + beta * math.pi * (DELTA * f_n**GAMMA) ** 2 * v_t  # (B.3)
    fit = fit_rub_sliding(f_t + rng.normal(0, 0.02, 400), f_n, v_t, DELTA, GAMMA)
    assert fit.mu == pytest.approx(mu, rel=5e-3)
    assert fit.beta_A == pytest.approx(beta, rel=3e-2)
    with pytest.raises(ContactModelError):
        fit_rub_sliding(f_t[:100], f_n[:100], v_t[:100], DELTA, GAMMA)


def test_the_torque_scale_is_the_intercept_of_b2_over_torsional_sliding_at_several_speeds():
    """A torque read 8 % low against the model's tau_max (2.28), plus a viscous torque growing
    with the turn rate: the scale is the v = 0 part, the viscous one the slope; one speed is refused."""
    rng = np.random.default_rng(5)
    params = ContactParams(mu=0.8, beta_A=0.0, delta=DELTA, gamma=GAMMA, k=4.0)
    f_n = rng.uniform(4.5, 5.5, 400)
    omega = np.repeat([0.1, 0.2, 0.3, 0.4], 100)
    rho = DELTA * f_n**GAMMA
    tau = 0.92 * np.array([params.tau_max(f) for f in f_n]) + 2e5 * math.pi * rho**4 * omega / 2
    fit = fit_torque_scale(tau + rng.normal(0, 2e-4, 400), f_n, -omega, params)
    assert fit.scale == pytest.approx(0.92, rel=5e-3)
    assert fit.viscous == pytest.approx(2e5, rel=0.2)
    with pytest.raises(ContactModelError):
        fit_torque_scale(tau[:100], f_n[:100], omega[:100], params)
