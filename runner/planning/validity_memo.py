"""A state-validity test that remembers its answers: OMPL's simplifier re-checks many states.

The shortcutting passes of a PathSimplifier interpolate between the same path vertices again and
again, so about half of its validity checks ask about a state already checked (measured on the
R4 queries of tasks/refill.yaml). A validity test is a pure function of the joint values, so an
answer looked up instead of recomputed is the same answer: paths stay bit-identical.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np


class ValidityMemo:
    """`valid` on OMPL states, each distinct state (its exact joint values) tested once."""

    def __init__(self, valid: Callable[[np.ndarray], bool], dim: int) -> None:
        self.valid = valid
        self.dim = dim
        self.answers: dict[tuple[float, ...], bool] = {}

    def __call__(self, state) -> bool:
        """Whether the OMPL state (its first `dim` values [rad]) is valid."""
        key = tuple([state[i] for i in range(self.dim)])
        answer = self.answers.get(key)
        if answer is None:
            answer = self.answers[key] = bool(self.valid(np.array(key)))
        return answer
