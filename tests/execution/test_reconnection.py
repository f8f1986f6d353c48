"""Exponential reconnection (4.9): it starts where the command is and converges onto the plan."""

from __future__ import annotations

import numpy as np
import pytest

from runner.execution.joint_reference import CommandState
from runner.execution.reconnection import ExponentialReconnection, offset, offset_coefficients

RNG = np.random.default_rng(3)


def _state() -> CommandState:
    return CommandState(RNG.normal(0, 0.3, 7), RNG.normal(0, 0.5, 7), RNG.normal(0, 2.0, 7))


def test_the_offset_matches_value_rate_and_curvature_at_t0() -> None:
    start, planned, alpha = _state(), _state(), 3.0
    d0 = offset(offset_coefficients(start, planned, alpha), alpha, 0.0)
    assert np.allclose(d0.q, start.q - planned.q)
    assert np.allclose(d0.qd, start.qd - planned.qd)
    assert np.allclose(d0.qdd, start.qdd - planned.qdd)


def test_the_offset_derivatives_are_those_of_its_position() -> None:
    """δ' and δ'' as returned agree with finite differences of δ."""
    c, alpha, h = offset_coefficients(_state(), _state(), 2.5), 2.5, 1e-5
    for tau in (0.0, 0.3, 1.1):
        left, mid, right = (offset(c, alpha, tau + k * h) for k in (-1, 0, 1))
        assert np.allclose((right.q - left.q) / (2 * h), mid.qd, atol=1e-5)
        assert np.allclose((right.qd - left.qd) / (2 * h), mid.qdd, atol=1e-4)


def test_the_command_starts_at_the_lift_state_and_keeps_the_plans_acceleration() -> None:
    """Position and velocity continue the previous command; the acceleration is the plan's own start."""
    start, planned = _state(), _state()
    q = ExponentialReconnection(start, planned, 3.0)(planned, 0.0)
    assert np.allclose(q.q, start.q) and np.allclose(q.qd, start.qd)
    assert np.allclose(q.qdd - planned.qdd, 0.0)


@pytest.mark.parametrize("alpha", [1.0, 3.0, 8.0])
def test_the_command_converges_onto_the_plan_at_rate_alpha(alpha: float) -> None:
    start = CommandState.at_rest(np.full(7, 0.05))
    connection = ExponentialReconnection(start, CommandState.at_rest(np.zeros(7)), alpha)
    tau = np.linspace(0.0, 10.0 / alpha, 200)
    residual = np.array([connection.residual(t) for t in tau])
    bound = 0.05 * (1 + alpha * tau + (alpha * tau) ** 2 / 2) * np.exp(-alpha * tau)
    assert np.all(residual <= bound + 1e-12)
    assert residual[-1] < 1e-3 * 0.05 * 10


def test_from_rest_the_command_never_strays_further_than_the_initial_offset() -> None:
    """The reason for keeping the plan's acceleration step: the offset only shrinks."""
    start, planned = (
        CommandState.at_rest(np.full(7, 0.05)),
        CommandState(np.zeros(7), np.zeros(7), np.full(7, 3.0)),
    )
    connection = ExponentialReconnection(start, planned, 3.0)
    residual = [connection.residual(t) for t in np.linspace(0.0, 3.0, 300)]
    assert max(residual) <= 0.05 + 1e-12
    assert np.all(np.diff(residual) <= 1e-12)
