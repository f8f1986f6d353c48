"""Equilibria and stability of the slider model (3.8)-(3.9), observed by simulating it."""

import itertools

import numpy as np
import pytest

from skills.contact.exceptions import ContactModelError
from skills.contact.planar_slider import PlanarSlider, SliderLoad, SliderState, _rk4, slider_rates

J, SIGMA0, G, SIGMA1 = 1.1e-3, 50.0, 0.02, 0.002  # table 3.1 J, sigma0; g, sigma1 of a ~5 N grasp


def simulate(u, state, seconds, dt=1e-3, sigma1=SIGMA1):
    slider = PlanarSlider(J, SIGMA0, SliderState(*state))
    trajectory = [slider.state]
    for _ in range(int(seconds / dt)):
        trajectory.append(slider.step(dt, SliderLoad(u, G, sigma1)))
    return np.array(trajectory)


@pytest.mark.parametrize("u", [-0.015, 0.0, 0.012])
def test_theorem_3_1_stuck_equilibrium_is_globally_attractive(u):
    """|u| < g: every start converges to (u/sigma0, 0), eq. (3.20)."""
    starts = itertools.product((-2 * G / SIGMA0, 0.0, 2 * G / SIGMA0), (-5.0, 0.0, 5.0))
    for start in starts:
        final = simulate(u, start, seconds=6.0)[-1]
        assert abs(final[1]) < 2e-3, start
        assert final[0] == pytest.approx(u / SIGMA0, abs=0.02 * G / SIGMA0), start


def test_proposition_3_1_rectangle_is_positively_invariant():
    u = 0.01
    box = np.array([G / SIGMA0, G / SIGMA1])
    for start in ((0.9 * G / SIGMA0, 0.9 * G / SIGMA1), (-0.9 * G / SIGMA0, 0.0)):
        trajectory = simulate(u, start, seconds=1.0)
        assert np.all(np.abs(trajectory) <= box * (1 + 1e-9))


@pytest.mark.parametrize("u", [0.03, -0.03])
def test_propositions_3_2_and_3_3_sliding(u):
    """|u| > g: (3.20) is unstable (3.23 holds) and the sliding equilibrium (3.21)/(3.22) attracts."""
    alpha = abs(u) / G
    assert SIGMA0 > SIGMA1**2 / (4 * J * (alpha - 1))  # condition (3.23)
    trajectory = simulate(u, (u / SIGMA0, 1e-9 * np.sign(u)), seconds=8.0)
    s = np.sign(u)
    expected = (s * G / SIGMA0, (u - s * G) / SIGMA1)  # (3.21) for u > 0, (3.22) for u < 0
    assert trajectory[-1] == pytest.approx(expected, rel=1e-3)
    # left the stuck equilibrium though it started 1e-9 rad/s from it:
    assert abs(trajectory[-1][1]) > 1.0


def test_stuck_equilibrium_is_an_equilibrium_even_when_sliding_is_possible():
    """Remark 3.2: exactly at (3.20) with |u| > g the model stays put (unstable, not moving)."""
    final = simulate(0.03, (0.03 / SIGMA0, 0.0), seconds=0.5)[-1]
    assert tuple(final) == pytest.approx((0.03 / SIGMA0, 0.0))


def test_invalid_slider_raises():
    with pytest.raises(ContactModelError):
        PlanarSlider(inertia=0.0)


def test_stiff_viscous_case_stays_finite_and_relaxes_to_its_quasi_static_velocity():
    """Saturated |c~| = 100 makes sigma_1 ~ 1e4 x larger: the stable split step takes over."""
    from skills.contact.planar_slider import integrate_slider

    load = SliderLoad(u=0.02, g=3.0, sigma1=60.0)
    state = integrate_slider(SliderState(0.0, 0.0), 2e-3, load, inertia=1.1e-5, sigma0=SIGMA0)
    assert all(np.isfinite(state))
    assert state.omega == pytest.approx((0.02 - SIGMA0 * state.zeta) / 60.0, rel=1e-2)


def _rk4_by_rates(state: SliderState, h: float, n: int, load: SliderLoad) -> tuple[float, float]:
    """The classical RK4 of slider_rates, stage by stage (the form (3.8)-(3.9) reads in)."""
    zeta, omega = state
    for _ in range(n):
        k1 = slider_rates(zeta, omega, load, 1.1e-5, 50.0)
        k2 = slider_rates(zeta + 0.5 * h * k1[0], omega + 0.5 * h * k1[1], load, 1.1e-5, 50.0)
        k3 = slider_rates(zeta + 0.5 * h * k2[0], omega + 0.5 * h * k2[1], load, 1.1e-5, 50.0)
        k4 = slider_rates(zeta + h * k3[0], omega + h * k3[1], load, 1.1e-5, 50.0)
        zeta, omega = (
            zeta + h / 6.0 * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0]),
            omega + h / 6.0 * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1]),
        )
    return zeta, omega


def test_written_out_rk4_is_bit_identical_to_rk4_of_the_rates():
    rng = np.random.default_rng(3)
    for _ in range(2000):  # stable steps (h |lambda| < 2) over sticking and sliding states
        zeta, omega, u = rng.normal(0.0, [1e-3, 0.5, 0.05]).tolist()
        g, s1 = rng.uniform([1e-3, 0.0], [0.05, 1e-3]).tolist()
        h, n = float(rng.uniform(1e-5, 4e-4)), int(rng.integers(1, 4))
        state, load = SliderState(zeta, omega), SliderLoad(u, g, s1)
        expected = _rk4_by_rates(state, h, n, load)
        assert all(np.isfinite(expected))
        assert _rk4(zeta, omega, h, load, 1.1e-5, 50.0, n) == expected
