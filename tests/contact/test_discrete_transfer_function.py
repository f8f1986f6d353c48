import math

import pytest

from skills.contact.discrete_transfer_function import DiscreteTransferFunction
from skills.contact.exceptions import ContactModelError


def test_tustin_lead_lag_step_response_follows_the_continuous_one():
    """C_d = k_d (s+z)/(s+p) (3.52): step response k_d (z/p + (1 - z/p) e^(-p t))."""
    k_d, z, p, dt = 10.0, 250.0, 7.0, 1e-3
    f = DiscreteTransferFunction([k_d, k_d * z], [1.0, p])
    for i in range(3000):
        y = f.step(dt, 1.0)
        t = (i + 0.5) * dt  # the bilinear map is centred half a sample back
        if i >= 5:
            assert y == pytest.approx(k_d * (z / p + (1 - z / p) * math.exp(-p * t)), rel=2e-3)
    assert y == pytest.approx(k_d * z / p, rel=1e-6)


def test_integrator_ramps():
    f = DiscreteTransferFunction([2.0], [1.0, 0.0])
    values = [f.step(0.01, 1.0) for _ in range(100)]
    assert values[-1] == pytest.approx(2.0 * 0.995, rel=1e-9)


def test_peek_does_not_change_state():
    f = DiscreteTransferFunction([1.0], [1.0, 0.0])
    f.peek(0.1, 5.0)
    assert f.step(0.1, 0.0) == 0.0


def test_improper_transfer_function_raises():
    with pytest.raises(ContactModelError):
        DiscreteTransferFunction([1.0, 0.0, 0.0], [1.0, 1.0])
