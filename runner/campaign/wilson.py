"""The Wilson score interval of a binomial success rate (Wilson 1927), 95 % by default."""

from __future__ import annotations

import math
from typing import NamedTuple

Z_95 = 1.959963984540054  # the standard normal's 97.5 % quantile


class Interval(NamedTuple):
    """A confidence interval of a rate [-], low <= high, both within [0, 1]."""

    low: float
    high: float


def wilson_interval(successes: int, trials: int, z: float = Z_95) -> Interval:
    """The Wilson score interval of `successes` out of `trials`; (0, 1) when there are none."""
    if trials <= 0:
        return Interval(0.0, 1.0)
    p = successes / trials
    z2n = z * z / trials
    centre = (p + z2n / 2) / (1 + z2n)
    half = z * math.sqrt(p * (1 - p) / trials + z2n / (4 * trials)) / (1 + z2n)
    low = 0.0 if successes == 0 else max(0.0, centre - half)  # exact at the ends, not 1 - 1e-16
    high = 1.0 if successes == trials else min(1.0, centre + half)
    return Interval(low, high)
