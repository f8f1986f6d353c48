import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from skills.contact.discrete_transfer_function import DiscreteTransferFunction, tustin_coefficients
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


def test_a_static_gain_is_its_ratio():
    f = DiscreteTransferFunction([3.0], [2.0])
    assert [f.step(0.01, 1.0), f.step(0.01, -2.0)] == [1.5, -3.0]


@pytest.mark.parametrize("seed", range(3))
def test_tustin_coefficients_are_scipy_cont2discrete_bit_for_bit(seed):
    """The discretisation without scipy.signal gives its very numbers (float equality), for the
    controllers' own filters (C_d of (3.52), C_omega of (3.60)) and random proper ones."""
    from scipy.signal import cont2discrete

    rng = np.random.default_rng(seed)
    cases = [
        ([10.0, 2500.0], [1.0, 7.0]),
        ([-20 * 2.639 * 0.5081, -20 * 3.1471, -20.0], [8.681 * 0.0753, 8.7563, 1.0, 0.0]),
    ]
    for _ in range(200):
        n = int(rng.integers(2, 6))
        den = rng.normal(size=n) * 10 ** rng.uniform(-3, 3, size=n)
        num = rng.normal(size=int(rng.integers(1, n + 1))) * 10 ** rng.uniform(-3, 3)
        cases.append((list(num), list(den)))
    for num, den in cases:
        for dt in (1e-3, 2e-3, 0.05):
            b, a, _ = cont2discrete((num, den), dt, method="bilinear")
            ours_b, ours_a = tustin_coefficients(num, den, dt)
            assert np.squeeze(b).tolist() == ours_b.tolist()
            assert np.asarray(a).tolist() == ours_a.tolist()


def test_the_contact_model_loads_without_scipy_signal():
    """scipy.signal (and the scipy.stats it pulls in) cost ~0.5 s of a run's execution to import."""
    code = "import sys, skills.contact, skills.modal_grasp; print('scipy.signal' in sys.modules)"
    env = dict(os.environ, PYTHONPATH=str(Path(__file__).resolve().parents[2]))
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, env=env
    )
    assert out.stdout.strip() == "False"
