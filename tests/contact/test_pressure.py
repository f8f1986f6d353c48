import math

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.optimize import brentq

from skills.contact.exceptions import ContactModelError
from skills.contact.pressure import PressureDistribution, contact_radius, nu, tau_n_max, xi, xi_nu


def test_xi_nu_range_of_appendix_b2_maps_to_k_range():
    """B.2: xi_k nu_k in [0.3036, 0.3214] corresponds to k in [2.478, 4.817]."""
    assert xi_nu(2.478) == pytest.approx(0.3036, abs=5e-5)
    assert xi_nu(4.817) == pytest.approx(0.3214, abs=5e-5)
    k_lo = brentq(lambda k: xi_nu(k) - 0.3036, 2.0, 50.0)
    k_hi = brentq(lambda k: xi_nu(k) - 0.3214, 2.0, 50.0)
    assert k_lo == pytest.approx(2.478, abs=5e-3)
    assert k_hi == pytest.approx(4.817, abs=5e-3)


def test_xi_nu_is_increasing_in_k_as_in_figure_b5():
    values = [xi_nu(k) for k in np.linspace(2.0, 60.0, 200)]
    assert np.all(np.diff(values) > 0.0)


def test_hertz_limit_k2_gives_eq_2_20():
    """k = 2: tau_nmax = 3 pi / 16 mu f_n rho, eq. (2.20)."""
    assert xi(2.0) == pytest.approx(1.5)
    mu, delta, gamma, f_n = 0.7, 0.004824, 0.2545, 5.0
    rho = contact_radius(f_n, delta, gamma)
    assert tau_n_max(f_n, mu, delta, gamma, 2.0) == pytest.approx(3 * math.pi / 16 * mu * f_n * rho)


def test_uniform_limit_k_inf_gives_two_thirds_mu_fn_rho():
    """k -> inf: xi -> 1, nu -> 1/3, so tau_nmax = 2/3 mu f_n rho (the thesis' (2.22) prints 3/2)."""
    assert xi(math.inf) == 1.0 and nu(math.inf) == pytest.approx(1.0 / 3.0)
    assert xi(1e7) == pytest.approx(1.0, abs=1e-5)
    assert nu(1e7) == pytest.approx(1.0 / 3.0, abs=1e-5)


@pytest.mark.parametrize("k", [2.0, 3.0, 4.0, 10.0])
def test_nu_matches_its_defining_integral_eq_2_27(k):
    value, _ = quad(lambda r: r**2 * (1 - r**k) ** (1 / k), 0, 1)
    assert nu(k) == pytest.approx(value, rel=1e-8)


@pytest.mark.parametrize("k", [2.0, 4.0, math.inf])
def test_pressure_integrates_to_the_normal_force(k):
    pressure = PressureDistribution(k, delta=0.004824, gamma=0.2545)
    f_n = 7.0
    rho = pressure.radius(f_n)
    total, _ = quad(
        lambda r: 2 * math.pi * r * float(pressure(np.array(r), f_n)), 0, rho, limit=200
    )
    assert total == pytest.approx(f_n, rel=1e-6)


def test_invalid_shape_raises_contact_model_error():
    with pytest.raises(ContactModelError):
        xi(-1.0)
