"""The 95 % Wilson score interval against published values (Newcombe 1998, table I)."""

from __future__ import annotations

import pytest

from runner.campaign.wilson import wilson_interval


@pytest.mark.parametrize(
    ("successes", "trials", "low", "high"),
    [
        (81, 263, 0.2553, 0.3662),  # Newcombe 1998, table I, example (a)
        (15, 148, 0.0624, 0.1605),  # example (b)
        (0, 20, 0.0, 0.1611),  # example (c)
        (1, 29, 0.0061, 0.1718),  # example (d)
        (5, 10, 0.2366, 0.7634),
        (2, 2, 0.3424, 1.0),
    ],
)
def test_the_interval_matches_published_values(successes, trials, low, high):
    interval = wilson_interval(successes, trials)
    assert interval.low == pytest.approx(low, abs=1e-4)
    assert interval.high == pytest.approx(high, abs=1e-4)


def test_all_successes_reach_one_and_none_reach_zero():
    assert wilson_interval(10, 10).high == 1.0
    assert wilson_interval(0, 10).low == 0.0


def test_without_trials_the_rate_is_unknown_anywhere_in_zero_to_one():
    assert tuple(wilson_interval(0, 0)) == (0.0, 1.0)


def test_the_interval_holds_the_observed_rate_and_narrows_with_more_trials():
    small, large = wilson_interval(37, 48), wilson_interval(370, 480)
    assert small.low < 37 / 48 < small.high
    assert small.low < large.low < large.high < small.high
