"""A continuous transfer function run as a Tustin-discretised difference equation, one sample per step.

The discretisation (once per distinct dt) is scipy.signal.cont2discrete's bilinear path for a
transfer function, operation for operation (controller canonical state space, the generalised
bilinear transform at alpha = 1/2, back to a transfer function through numpy.poly), so it gives
the very same coefficients without importing scipy.signal, which pulls scipy.stats in: ~0.47 s
of every run's execution, when the executor loads the grasp skills. The per-sample update is
hand-written scalar code (direct form II transposed) because scipy's filters carry tens of
microseconds of overhead per call at a 1 kHz loop.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from scipy import linalg

from skills.contact.exceptions import ContactModelError

ALPHA = 0.5  # the generalised bilinear transform's weight that is Tustin's method [-]
NEGLIGIBLE = 1e-14  # leading numerator coefficients scipy's normalize trims as zero


def _state_space(num: np.ndarray, den: np.ndarray) -> tuple[np.ndarray, ...]:
    """(A, B, C, D) in controller canonical form of num/den, as scipy.signal.tf2ss forms them."""
    num, den = num / den[0], den / den[0]
    leading = 0
    while leading < len(num) - 1 and abs(num[leading]) <= NEGLIGIBLE:
        leading += 1
    num = num[leading:]
    k = len(den)
    num = np.hstack((np.zeros((1, k - num.size)), num[None, :]))
    A = np.r_[-np.array([den[1:]]), np.eye(k - 2, k - 1)]
    B = np.eye(k - 1, 1)
    C = num[:, 1:] - np.outer(num[:, 0], den[1:])
    return A, B, C, num[:, :1]


def _tustin(A, B, C, D, dt: float) -> tuple[np.ndarray, ...]:
    """The discrete (A, B, C, D) of scipy.signal.cont2discrete's "gbt" method at ALPHA."""
    ima = np.eye(A.shape[0]) - ALPHA * dt * A
    ad = linalg.solve(ima, np.eye(A.shape[0]) + (1.0 - ALPHA) * dt * A)
    bd = linalg.solve(ima, dt * B)
    cd = linalg.solve(ima.transpose(), C.transpose()).transpose()
    return ad, bd, cd, D + ALPHA * np.dot(C, bd)


def tustin_coefficients(
    num: Sequence[float], den: Sequence[float], dt: float
) -> tuple[np.ndarray, np.ndarray]:
    """(b, a) of num(s)/den(s) discretised by Tustin's method with step dt [s], highest power of
    z first: cont2discrete((num, den), dt, method="bilinear")'s numbers, for len(den) >= 2."""
    A, B, C, D = _state_space(np.asarray(num, float), np.asarray(den, float))
    ad, bd, cd, dd = _tustin(A, B, C, D, dt)
    a = np.poly(ad)
    b = np.poly(ad - np.dot(bd, np.atleast_2d(cd[0, :]))) + (dd[0] - 1) * a
    return b, a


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
        if len(self.den) == 1:  # a static gain: no state, the gain num/den is all there is
            self._b, self._a, self._dt = [self.num[0] / self.den[0]], [1.0], dt
            return
        b, a = tustin_coefficients(self.num, self.den, dt)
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
