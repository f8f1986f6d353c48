import math

import numpy as np
import pytest

from skills.contact.limit_surface import LimitSurfaceCache, sigma_abs_of_wrench


@pytest.mark.parametrize("k", [2.0, 4.0, math.inf])
def test_fast_agrees_with_reference_to_1e3_on_minus_1e3_to_1e3(surfaces, k):
    rng = np.random.default_rng(3)
    c = np.concatenate(
        [
            rng.uniform(-1e3, 1e3, 300),
            rng.uniform(-3, 3, 300),
            np.sign(rng.uniform(-1, 1, 300)) * 10 ** rng.uniform(-6, 3, 300),
        ]
    )
    ls = surfaces[k]
    assert np.max(np.abs(ls.ft_star(c) - ls.ft_star_reference(c))) < 1e-3
    assert np.max(np.abs(ls.tau_star(c) - ls.tau_star_reference(c))) < 1e-3
    # Margin actually achieved, so a regression shows long before the 1e-3 requirement:
    assert np.max(np.abs(ls.tau_star(c) - ls.tau_star_reference(c))) < 1e-5


def test_fast_limits(ls):
    np.testing.assert_allclose(ls.ft_star(np.array([np.inf, -np.inf, 0.0])), [-1, 1, 0], atol=1e-12)
    assert float(ls.tau_star(0.0)) == pytest.approx(1.0, abs=1e-12)
    assert float(ls.tau_star(np.inf)) == pytest.approx(0.0, abs=1e-12)


def test_sign_rules_2_41_to_2_44(ls):
    c = np.array([-30.0, -1.0, -0.1, 0.1, 1.0, 30.0])
    assert np.all(np.sign(ls.ft_star(c)) == -np.sign(c))  # (2.41)
    assert np.all(ls.tau_star(c) > 0)  # (2.42)
    for omega in (-2.0, 3.0):
        f, tau = ls.point(c, omega)
        assert np.all(np.sign(tau) == -np.sign(omega))  # (2.43)
        assert np.all(np.sign(f) * np.sign(tau) == -np.sign(c))  # (2.44)


def test_scalar_path_matches_vectorised_path_and_its_slopes(ls):
    for a in (0.0, 1e-7, 0.3, 1.0, 7.0, 900.0):
        v = ls.star(a)
        assert v.ft == pytest.approx(float(ls.ft_star(a)), abs=1e-14)
        assert v.tau == pytest.approx(float(ls.tau_star(a)), abs=1e-14)
        h = 1e-6 * max(a, 1.0)
        assert v.dtau == pytest.approx(
            (ls.star(a + h).tau - ls.star(max(a - h, 0)).tau) / (a + h - max(a - h, 0)),
            rel=1e-3,
            abs=1e-6,
        )


@pytest.mark.parametrize("k", [2.0, math.inf])
def test_sigma_abs_is_invertible_on_each_half_plane_figure_2_8(surfaces, k):
    c = np.linspace(1e-4, 100.0, 5000)
    s = surfaces[k].sigma_abs(c, 0.2545)
    assert np.all(np.diff(s) > 0)
    np.testing.assert_allclose(surfaces[k].sigma_abs(-c, 0.2545), s)


def test_sigma_of_wrench_does_not_depend_on_normal_force():
    """Eq. (2.50) has no f_n: the sigma-curve is fixed by the wrench and the parameters."""
    assert sigma_abs_of_wrench(1.0, 0.01, 0.6, 0.004824, 0.2545, 0.31) == pytest.approx(
        2 * 0.31 * 0.004824 / (0.6**0.2545 * 0.01)
    )


def test_nls_depends_weakly_on_k(surfaces):
    """Figure 2.5/2.6: Hertz and uniform NLS differ by less than a tenth of their range."""
    c = np.linspace(-20, 20, 801)
    assert np.max(np.abs(surfaces[2.0].tau_star(c) - surfaces[math.inf].tau_star(c))) < 0.1
    assert np.max(np.abs(surfaces[2.0].ft_star(c) - surfaces[math.inf].ft_star(c))) < 0.1


def test_cache_owns_one_surface_per_k():
    cache = LimitSurfaceCache(intervals=64)
    assert cache.get(4) is cache.get(4.0)
    assert cache.get(2.0).k == 2.0


def test_values_asked_again_for_the_same_cor_are_the_same_numbers(ls):
    """values keeps its last answer: asked again, or after another |c~|, the numbers are those
    of the table's own evaluation (star's first two, the same cubic)."""
    rng = np.random.default_rng(7)
    for a in [*rng.uniform(0.0, 5.0, 20), 0.0, 1.0, 100.0, 1e300]:
        for _ in range(2):
            star = ls.star(a)
            assert ls.values(a) == (star.ft, star.tau)
