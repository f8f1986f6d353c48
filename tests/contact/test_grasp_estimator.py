import pytest

from skills.contact.cor_solver import CorRegion
from skills.contact.grasp_estimator import GraspEstimator
from skills.contact.grasp_force import min_grasp_force
from skills.contact.slip_observer import WrenchMeasurement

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
