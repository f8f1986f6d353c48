import numpy as np
import pytest

from skills.contact.grasp_force import f_nls_from_force, f_nls_from_torque, min_grasp_force

from .test_cor_solver import reference_dry


def test_min_grasp_force_recovers_the_force_whose_ls_holds_the_wrench(params, ls, solver):
    """f_nLS brings P onto P_LS (Fig. 2.7a): a wrench on the LS of f_n needs exactly f_n."""
    for f_n in (0.7, 4.0, 12.0):
        for c in (-40.0, -3.0, -0.6, -0.01, 0.2, 1.0, 25.0):
            f_t, tau_n = reference_dry(c, 1.0, f_n, params, ls)
            assert min_grasp_force(f_t, tau_n, params, solver) == pytest.approx(f_n, rel=1e-4)


def test_eqs_3_47_and_3_48_agree_where_both_are_regular(params, ls):
    for c in (0.3, 1.0, 3.0):
        f_t, tau_n = reference_dry(c, 1.0, 5.0, params, ls)
        v = ls.star(c)
        assert f_nls_from_force(f_t, -v.ft, params.mu) == pytest.approx(
            f_nls_from_torque(tau_n, v.tau, params), rel=1e-4
        )


def test_pure_translation_reduces_to_coulomb(params, ls):
    from skills.contact.cor_solver import CorSolver

    solver = CorSolver(params, ls)
    assert min_grasp_force(3.0, 0.0, params, solver) == pytest.approx(3.0 / params.mu, rel=1e-3)


def test_no_load_needs_no_force(params, solver):
    assert min_grasp_force(0.0, 0.0, params, solver) == 0.0
    assert np.isfinite(min_grasp_force(0.0, 0.02, params, solver))
