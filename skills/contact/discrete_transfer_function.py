"""A continuous transfer function run as a Tustin-discretised difference equation, one sample per step.

scipy.signal.cont2discrete does the discretisation (once per distinct dt); the per-sample
update is hand-written scalar code (direct form II transposed) because scipy's filters
carry tens of microseconds of overhead per call at a 1 kHz loop.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from scipy.signal import cont2discrete

from skills.contact.exceptions import ContactModelError


class DiscreteTransferFunction:
    """num(s)/den(s) (highest power first) evaluated sample by sample with the bilinear transform."""

    def __init__(self, num: Sequence[float], den: Sequence[float]) -> None:
        if len(num) > len(den) or den[0] == 0.0:
            raise ContactModelError("transfer function must be proper with den[0] != 0", (num, den))
        self.num = [float(v) for v in num]
        self.den = [float(v) for v in den]
        self._dt = 0.0
        self._b: list[float] = []
        self._a: list[float] = []
        self._state = [0.0] * (len(den) - 1)

    def _discretise(self, dt: float) -> None:
        if not any(self.num):  # a zero gain (e.g. k_d = 0) is legitimate; scipy warns on it
            self._b, self._a, self._dt = (
                [0.0] * len(self.den),
                [1.0] + [0.0] * (len(self.den) - 1),
                dt,
            )
            return
        b, a, _ = cont2discrete((self.num, self.den), dt, method="bilinear")
        b = np.atleast_1d(np.squeeze(b))
        self._b = (b / a[0]).tolist()
        self._a = (np.asarray(a) / a[0]).tolist()
        self._dt = dt

    def reset(self) -> None:
        """Zero the internal state (as if the input had always been 0)."""
        self._state = [0.0] * len(self._state)

    def peek(self, dt: float, x: float) -> tuple[float, list[float]]:
        """Output and next state for input x after a step dt [s], without committing them."""
        if dt != self._dt:
            if not dt > 0.0:
                raise ContactModelError("filter step dt must be > 0 [s]", dt)
            self._discretise(dt)
        b, a, z = self._b, self._a, self._state
        y = b[0] * x + (z[0] if z else 0.0)
        n = len(z)
        new = [0.0] * n
        for i in range(n):
            new[i] = b[i + 1] * x - a[i + 1] * y + (z[i + 1] if i + 1 < n else 0.0)
        return y, new

    def commit(self, state: list[float]) -> None:
        """Accept a state returned by peek (lets a caller freeze an integrator at saturation)."""
        self._state = state

    def step(self, dt: float, x: float) -> float:
        """Filter one input sample x taken dt [s] after the previous one; returns the output."""
        y, state = self.peek(dt, x)
        self._state = state
        return y
