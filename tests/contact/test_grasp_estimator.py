import numpy as np
import pytest

from skills.contact.cor_solver import CorRegion
from skills.contact.grasp_estimator import GraspEstimator
from skills.contact.grasp_force import min_grasp_force
from skills.contact.slip_observer import SlipObserver, WrenchMeasurement

from .conftest import EXACT
from .test_slip_observer import sliding_wrench


def test_estimate_while_sliding_uses_the_vcor_for_f_nls(params, ls, solver):
    """Outside the LS the CoR comes from the viscous line, f_nLS from the sigma-curve VCoR."""
    estimator = GraspEstimator(params, ls, cor_config=EXACT)
    measurement = sliding_wrench(0.5, 1.0, 4.0, params, ls)
    for _ in range(500):
        estimate = estimator.step(1e-3, measurement)
    assert estimate.region is CorRegion.OUTSIDE
    assert estimate.c_tilde == pytest.approx(0.5, rel=1e-3)
    assert estimate.f_nls == pytest.approx(
        min_grasp_force(measurement.f_t, measurement.tau_n, params, solver), rel=1e-9
    )
    assert estimate.f_nls > 4.0  # sliding: the applied force is below what would hold it
    assert estimate.omega_hat == pytest.approx(1.0, rel=1e-3)


def test_no_load_needs_no_force(params, ls):
    estimate = GraspEstimator(params, ls).step(1e-3, WrenchMeasurement(0.0, 0.0, 3.0))
    assert estimate.region is CorRegion.NO_LOAD and estimate.f_nls == 0.0


def test_sub_steps_of_one_sample_are_bit_identical_to_observer_steps_on_it(params, ls):
    """step(dt, m, 2) solves the CoR once per sample off the viscous branch: the same numbers
    as two observer steps on the sample, on every branch of (2.80)."""
    rng = np.random.default_rng(11)
    f_t, tau_n = rng.normal(0.0, [[0.5], [2e-3]], (2, 3000))
    f_n = rng.uniform(1.0, 8.0, 3000)  # [N] a grasp: near f_n = 0 the observer runs away
    samples = [WrenchMeasurement(*w) for w in zip(f_t, tau_n, f_n)]
    estimator = GraspEstimator(params, ls, fingers=2)
    reference = SlipObserver(params, ls, fingers=2)
    regions = set()
    for m in samples:
        estimate = estimator.step(0.002, m, substeps=2)
        reference.step(0.001, m)
        expected = reference.step(0.001, m)
        regions.add(expected.cor.region)
        assert np.isfinite(expected.omega_hat)
        assert (estimate.c_tilde, estimate.omega_hat, estimate.g, estimate.y) == (
            expected.c_tilde,
            expected.omega_hat,
            expected.g,
            expected.y,
        )
    assert {CorRegion.INSIDE, CorRegion.OUTSIDE, CorRegion.PURE_TRANSLATION} <= regions
