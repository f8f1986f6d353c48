"""Inverse LS (2.80). Wrenches come from the *reference* LS integration plus the closed-form
viscous terms, and are inverted with the fast table, so the round trips also test the table."""

import math

import numpy as np
import pytest

from skills.contact.cor_solver import CorRegion, CorSolver, CorSolverConfig, cor_from_wrench
from skills.contact.exceptions import ContactModelError
from skills.contact.viscous_limit_surface import viscous_wrench

from .conftest import EXACT

C_TILDES = np.concatenate([np.linspace(-50, 50, 41), [-0.05, 0.05, -1.0, 1.0]])


def reference_dry(c, omega, f_n, params, ls):
    """(f_tLS, tau_nLS) = -sign(omega) (f~* f_tmax, tau~* tau_nmax), reference integration."""
    s = math.copysign(1.0, omega)
    return (
        -s * float(ls.ft_star_reference(c)) * params.ft_max(f_n),
        -s * float(ls.tau_star_reference(c)) * params.tau_max(f_n),
    )


def _close(c_est, c):
    return abs(c_est - c) <= 1e-3 * abs(c) + 1e-9


@pytest.mark.parametrize("omega", [-1.0, 1.0])
def test_round_trip_dry_inside_the_ls_at_several_normal_forces(params, ls, solver, omega):
    """A wrench on the LS of f_nLS, held with f_n > f_nLS, gives back its VCoR (Definition 2.1)."""
    for f_nls in (0.5, 3.0):
        for c in C_TILDES:
            f_t, tau_n = reference_dry(c, omega, f_nls, params, ls)
            for f_n in (1.2 * f_nls, 3.0 * f_nls, 10.0 * f_nls):
                est = solver.solve(f_t, tau_n, f_n)
                assert est.region in (CorRegion.INSIDE, CorRegion.PURE_ROTATION)
                assert _close(est.c_tilde, c), (c, f_n, est)


@pytest.mark.parametrize("omega", [-1.0, 1.0])
def test_round_trip_dry_on_the_ls(params, ls, solver, omega):
    for f_n in (0.5, 2.0, 8.0):
        for c in C_TILDES:
            f_t, tau_n = reference_dry(c, omega, f_n, params, ls)
            assert _close(solver.solve(f_t, tau_n, f_n).c_tilde, c)


@pytest.mark.parametrize("omega", [-2.0, -0.3, 0.3, 2.0])
def test_round_trip_with_viscous_friction_outside_the_ls(params, ls, solver, omega):
    for f_n in (0.5, 2.0, 8.0):
        for c in C_TILDES:
            f_d, tau_d = reference_dry(c, omega, f_n, params, ls)
            f_v, tau_v = viscous_wrench(c * params.radius(f_n), omega, f_n, params)
            est = solver.solve(f_d + f_v, tau_d + tau_v, f_n)
            assert est.region in (CorRegion.OUTSIDE, CorRegion.PURE_ROTATION)
            assert _close(est.c_tilde, c), (c, f_n, omega, est)


def test_vcor_does_not_depend_on_normal_force(params, solver):
    """Inside the limit volume the VCoR comes from sigma (2.50), which has no f_n in it."""
    f_t, tau_n = 0.8, 0.004
    estimates = [solver.solve(f_t, tau_n, f_n) for f_n in (5.0, 10.0, 20.0, 40.0)]
    assert all(e.region is CorRegion.INSIDE for e in estimates)
    assert np.ptp([e.c_tilde for e in estimates]) < 1e-9


def test_sign_of_cor_is_minus_sign_f_times_sign_tau_eq_2_53(solver):
    for f_t in (-0.5, 0.5):
        for tau_n in (-0.003, 0.003):
            c = solver.solve(f_t, tau_n, 10.0).c_tilde
            assert math.copysign(1.0, c) == -math.copysign(1.0, f_t) * math.copysign(1.0, tau_n)


def test_zero_torque_saturates_at_c_max_with_the_sign_rule(params, ls):
    cfg = CorSolverConfig(c_tilde_max=80.0)
    solver = CorSolver(params, ls, cfg)
    est = solver.solve(2.0, 0.0, 5.0)
    assert est.region is CorRegion.PURE_TRANSLATION and est.c_tilde == -80.0
    assert solver.solve(2.0, -1e-5, 5.0).c_tilde == 80.0  # tiny tau of the measured sign
    assert solver.solve(-2.0, 1e-5, 5.0).c_tilde == 80.0


def test_zero_force_is_pure_rotation(params, ls):
    est = CorSolver(params, ls).solve(0.0, 0.01, 5.0)
    assert est.region is CorRegion.PURE_ROTATION and est.c_tilde == 0.0


def test_no_contact_load_holds_the_previous_estimate(params, ls):
    solver = CorSolver(params, ls)
    first = solver.solve(0.5, 0.004, 5.0).c_tilde
    est = solver.solve(0.0, 0.0, 5.0)
    assert est.region is CorRegion.NO_LOAD and est.c_tilde == first
    assert cor_from_wrench(0.0, 0.0, 5.0, params, ls) == 0.0


def test_never_nan_never_raises_on_finite_input(params, ls):
    rng = np.random.default_rng(7)
    solver = CorSolver(params, ls, EXACT)
    samples = np.column_stack(
        [
            np.sign(rng.normal(size=3000)) * 10 ** rng.uniform(-12, 3, 3000),
            np.sign(rng.normal(size=3000)) * 10 ** rng.uniform(-12, 1, 3000),
            np.where(
                rng.uniform(size=3000) < 0.1,
                rng.uniform(-5, 0, 3000),
                10 ** rng.uniform(-300, 3, 3000),
            ),
        ]
    )
    for f_t, tau_n, f_n in samples:
        est = solver.solve(f_t, tau_n, f_n)
        assert math.isfinite(est.c_tilde) and abs(est.c_tilde) <= EXACT.c_tilde_max


def test_warm_start_gives_the_same_answer_as_a_cold_start(params, ls):
    warm = CorSolver(params, ls, EXACT)
    for f_t, tau_n, f_n in [(0.3, 0.004, 5.0), (-2.0, 0.0002, 3.0), (0.1, -0.01, 9.0)]:
        assert warm.solve(f_t, tau_n, f_n).c_tilde == pytest.approx(
            cor_from_wrench(f_t, tau_n, f_n, params, ls, EXACT), rel=1e-6
        )


def test_non_finite_input_raises(params, ls):
    with pytest.raises(ContactModelError):
        CorSolver(params, ls).solve(float("nan"), 0.0, 1.0)


def test_zero_thresholds_and_underflowing_wrenches_stay_finite(params, ls):
    solver = CorSolver(params, ls, CorSolverConfig(torque_eps=0.0, force_eps=0.0))
    for f_t, tau_n, f_n in [(1e-300, 0.01, 5.0), (1.0, 1e-320, 5.0), (1e-300, 1e-300, 1e-300)]:
        assert math.isfinite(solver.solve(f_t, tau_n, f_n).c_tilde)


@pytest.mark.parametrize("omega", [-1.0, 1.0])
def test_a_finite_cor_at_a_small_normal_force_reads_back_with_the_default_thresholds(
    params, ls, omega
):
    """Issue 13 item 4; this checks the code against its own equations (the LS (2.39)-(2.40) by
    reference integration, inverted by (2.80)), not against a measurement.

    A wrench made at c~ = -7 with f_n = 4 N has |tau_n| ~ 7e-4 N m: under the author's absolute
    1 mN m it read back as the saturated -100; the threshold tied to tau_max(f_n) lets it through,
    and so does the floor of the cell's sensor noise (2e-4 N m).
    """
    f_t, tau_n = reference_dry(-7.0, omega, 4.0, params, ls)
    assert 2e-4 < abs(tau_n) < 1e-3  # the case the absolute threshold saturated
    for config in (CorSolverConfig(), CorSolverConfig(torque_eps=2e-4)):
        est = CorSolver(params, ls, config).solve(f_t, tau_n, 4.0)
        assert est.region is CorRegion.INSIDE
        assert est.c_tilde == pytest.approx(-7.0, rel=1e-3)
    old = CorSolver(params, ls, CorSolverConfig(torque_eps=1e-3, torque_fraction=0.0))
    assert abs(old.solve(f_t, tau_n, 4.0).c_tilde) == 100.0  # the bug, reproduced


def test_the_torque_threshold_scales_with_tau_max(params, ls):
    """A thousandth of tau_max(f_n) (2.32), floored by the noise: it grows as f_n^(gamma + 1)."""
    solver = CorSolver(params, ls, CorSolverConfig(torque_eps=1e-6))
    low, high = solver.torque_threshold(1.0), solver.torque_threshold(10.0)
    assert low == pytest.approx(1e-3 * params.tau_max(1.0))
    assert high / low == pytest.approx(10.0 ** (params.gamma + 1.0))
    assert solver.torque_threshold(0.0) == solver.torque_threshold(None) == 1e-6
