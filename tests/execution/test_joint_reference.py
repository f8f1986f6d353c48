"""A spline sampled ahead for a loop gives the very numbers of one evaluation per sample."""

from __future__ import annotations

import numpy as np
from scipy.interpolate import CubicSpline

from runner.backends.sim.plugin import simulated_cell
from runner.execution.control_loop import ControlLoop
from runner.execution.execution_trace import ExecutionTrace
from runner.execution.joint_reference import SampledSpline, SegmentSpline, spline_state
from runner.planning.segment import constant_segment
from runner.robot import Robot


def a_spline(seed: int) -> CubicSpline:
    rng = np.random.default_rng(seed)
    t = np.cumsum(rng.uniform(0.01, 0.3, 12))
    return CubicSpline(t - t[0], rng.normal(size=(12, 7)), axis=0, bc_type="clamped")


def test_sampled_states_equal_one_evaluation_per_time_bit_for_bit():
    for seed in range(5):
        spline = a_spline(seed)
        end = float(spline.x[-1])
        taus = list(np.cumsum(np.full(int(end / 0.004) + 3, 0.004)))  # past the end too
        sampled = SampledSpline(spline, taus, end)
        for tau in taus:
            got, want = sampled(tau), spline_state(spline, min(tau, end))
            for a, b in zip(got, want):
                assert np.array_equal(a, b)


def test_a_time_not_foreseen_is_evaluated_when_asked():
    spline = a_spline(7)
    sampled = SampledSpline(spline, [0.1, 0.2], float(spline.x[-1]))
    got, want = sampled(0.123), spline_state(spline, 0.123)
    assert all(np.array_equal(a, b) for a, b in zip(got, want))


def test_the_loop_foresees_the_times_follow_asks_for(shipped):
    loop = ControlLoop(
        simulated_cell(shipped), Robot.from_cell(shipped.cell), 0.002, ExecutionTrace()
    )
    asked: list[float] = []
    for duration in (0.0, 0.003, 0.05, 0.1234):
        asked.clear()
        loop.follow(lambda tau: asked.append(tau) or loop.command, duration)
        assert asked == loop.taus(duration)


def test_a_segment_spline_plays_the_states_of_its_cubic_spline_bit_for_bit():
    """SegmentSpline.state finds its interval on a list: the numbers of spline_state, at float
    and numpy times, at the breakpoints and between them."""
    rng = np.random.default_rng(4)
    t = np.r_[0.0, np.cumsum(rng.uniform(0.01, 0.3, 11))]
    q = rng.normal(size=(12, 7))
    segment = constant_segment("test", t, q, np.zeros(len(t)), 0, 0.0)
    played = SegmentSpline(segment)
    times = [*t[:-1], *rng.uniform(0.0, t[-1], 40).tolist(), -0.1, 0.0]
    for time in times:
        got, want = played.state(time), spline_state(played.spline, max(time, 0.0))
        for a, b in zip(got, want):
            assert np.array_equal(a, b)
