"""The dwell at the end of a gripper pivot: f_nP held until omega-hat says the object stopped."""

from __future__ import annotations

import pytest

from skills.exceptions import PivotSettlingError
from skills.pivot_settling import PivotSettling, PivotSettlingConfig

SAMPLE = 1.0 / 500.0


def _dwell(settling: PivotSettling, omega_hat: float, seconds: float = 1.0) -> float:
    """Seconds [s] the settling stays active under a constant omega_hat [rad/s]."""
    settling.begin(omega_hat)
    steps = 0
    while settling.step(SAMPLE, omega_hat) and steps * SAMPLE < seconds:
        steps += 1
    return steps * SAMPLE


def test_an_object_still_turning_keeps_the_dwell_on_up_to_its_bound() -> None:
    assert _dwell(PivotSettling(PivotSettlingConfig(longest=0.3)), 0.17) == pytest.approx(
        0.3, abs=2 * SAMPLE
    )


def test_an_object_that_stopped_ends_the_dwell_within_a_few_filter_constants() -> None:
    settling = PivotSettling(PivotSettlingConfig(omega_floor=0.02, time_constant=0.05))
    settling.begin(0.17)
    dwell = 0.0
    while settling.step(SAMPLE, 0.0):
        dwell += SAMPLE
    # 0.17 e^(-t/0.05) < 0.02 after t = 0.05 ln(8.5) = 0.107 s
    assert dwell == pytest.approx(0.107, abs=0.01)


def test_a_bound_of_zero_never_dwells() -> None:
    settling = PivotSettling(PivotSettlingConfig(longest=0.0))
    settling.begin(0.5)
    assert not settling.active and not settling.step(SAMPLE, 0.5)


@pytest.mark.parametrize(
    "kwargs", [{"omega_floor": 0.0}, {"time_constant": -1.0}, {"longest": -0.1}]
)
def test_a_configuration_out_of_range_is_refused_with_its_numbers(kwargs) -> None:
    with pytest.raises(PivotSettlingError) as error:
        PivotSettlingConfig(**kwargs)
    assert "pivot settling needs" in str(error.value)
