import math

import numpy as np
import pytest
from scipy.integrate import dblquad

from skills.contact.limit_surface_reference import ft_star_reference, tau_star_reference
from skills.contact.pressure import nu, xi


def _brute_force(c, k):
    """Eqs. (2.35)-(2.36) as written: a 2-D integral over the normalised patch."""

    def shape(r):
        return (1 - r**k) ** (1 / k) if math.isfinite(k) else 1.0

    def dist(r, t):
        return math.sqrt(max(r * r + c * c - 2 * c * r * math.cos(t), 1e-300))

    f, _ = dblquad(
        lambda r, t: r * (r * math.cos(t) - c) * shape(r) / dist(r, t),
        0,
        2 * math.pi,
        0,
        1,
        epsabs=1e-10,
        epsrel=1e-10,
    )
    tau, _ = dblquad(
        lambda r, t: r * r * (r - c * math.cos(t)) * shape(r) / dist(r, t),
        0,
        2 * math.pi,
        0,
        1,
        epsabs=1e-10,
        epsrel=1e-10,
    )
    return xi(k) / math.pi * f, tau / (2 * math.pi * nu(k))


@pytest.mark.parametrize("k", [2.0, math.inf])
@pytest.mark.parametrize("c", [0.4, 1.7])
def test_elliptic_reduction_matches_the_double_integral(c, k):
    f_ref, tau_ref = _brute_force(c, k)
    assert float(ft_star_reference(c, k)) == pytest.approx(f_ref, abs=1e-6)
    assert float(tau_star_reference(c, k)) == pytest.approx(tau_ref, abs=1e-6)


@pytest.mark.parametrize("k", [2.0, 4.0, math.inf])
def test_ft_star_tends_to_minus_sign_of_c_at_infinity(k):
    """f~* -> -1 as c~ -> +inf and +1 as c~ -> -inf (Coulomb, (2.15))."""
    far = np.array([1e6, -1e6, np.inf, -np.inf])
    np.testing.assert_allclose(ft_star_reference(far, k), [-1, 1, -1, 1], atol=1e-9)


@pytest.mark.parametrize("k", [2.0, 4.0, math.inf])
def test_tau_star_is_one_at_pure_rotation(k):
    """tau~*(0) = 1: at c~ = 0 the torque is tau_nmax, (2.17)."""
    assert float(tau_star_reference(0.0, k)) == pytest.approx(1.0, abs=1e-12)
    assert float(ft_star_reference(0.0, k)) == pytest.approx(0.0, abs=1e-12)


def test_singular_point_on_the_patch_edge_is_finite_and_continuous():
    """r~ = |c~| singularity: values either side of c~ = 1 stay close (integrable, no blow-up)."""
    c = np.array([1 - 1e-9, 1.0, 1 + 1e-9])
    f, tau = ft_star_reference(c, 4.0), tau_star_reference(c, 4.0)
    assert np.all(np.isfinite(f)) and np.ptp(f) < 1e-6 and np.ptp(tau) < 1e-6


def test_symmetry_f_odd_tau_even():
    c = np.array([0.3, 2.0, 40.0])
    np.testing.assert_allclose(ft_star_reference(-c, 4.0), -ft_star_reference(c, 4.0))
    np.testing.assert_allclose(tau_star_reference(-c, 4.0), tau_star_reference(c, 4.0))
