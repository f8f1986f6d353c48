"""The remembered validity test: the same answers as the test itself, each state asked once."""

from __future__ import annotations

import numpy as np
from ompl import base as ob

from runner.planning.validity_memo import ValidityMemo


def _space_information(checker) -> tuple[ob.RealVectorStateSpace, ob.SpaceInformation]:
    space = ob.RealVectorStateSpace(2)
    bounds = ob.RealVectorBounds(2)
    bounds.setLow(-1.0)
    bounds.setHigh(1.0)
    space.setBounds(bounds)
    si = ob.SpaceInformation(space)
    si.setStateValidityChecker(checker)
    si.setup()
    return space, si


def test_a_remembered_answer_is_the_test_s_own_and_each_distinct_state_is_tested_once():
    asked = []

    def valid(x: np.ndarray) -> bool:
        asked.append(tuple(x))
        return bool(np.hypot(*x) > 0.5)  # a disc of invalid states about the origin

    memo = ValidityMemo(valid, 2)
    space, si = _space_information(memo)
    rng = np.random.default_rng(0)
    points = rng.uniform(-1, 1, (50, 2))
    state = space.allocState()
    for x in [*points, *points[::-1], *points[:10]]:
        state[0], state[1] = float(x[0]), float(x[1])
        assert si.isValid(state) == (np.hypot(*x) > 0.5)
    assert sorted(asked) == sorted({tuple(p) for p in points})


def test_motions_checked_twice_cost_one_validity_test_per_state():
    calls = []
    memo = ValidityMemo(lambda x: calls.append(1) or abs(x[0]) > 0.05, 2)
    space, si = _space_information(memo)
    a, b = space.allocState(), space.allocState()
    a[0], a[1], b[0], b[1] = -0.9, 0.2, -0.1, 0.8
    assert si.checkMotion(a, b)
    first = len(calls)
    assert si.checkMotion(a, b)
    assert len(calls) == first > 0
