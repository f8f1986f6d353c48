"""The control loop's clock: deadlines kept from the previous one, late ticks counted."""

from __future__ import annotations

import time

from runner.backends.ros2.loop_clock import LoopClock


def test_work_between_ticks_does_not_stretch_the_period():
    clock = LoopClock(tolerance=0.05)
    clock.start()
    for _ in range(10):
        time.sleep(0.005)  # the control work of a tick, shorter than the period
        clock.advance(0.02, lambda _: None)
    assert 0.2 <= clock.now() < 0.2 + 0.05 + 0.02  # ten periods, not ten periods + the work
    assert clock.stats().late == 0


def test_a_tick_that_starts_after_its_deadline_is_counted_late():
    clock = LoopClock(tolerance=0.002)
    clock.start()
    clock.advance(0.001, lambda _: None)
    time.sleep(0.05)
    clock.advance(0.001, lambda _: None)
    stats = clock.stats()
    assert stats.ticks == 2 and stats.late == 1 and stats.worst_lateness >= 0.04


def test_a_stalled_source_ends_the_wait():
    frozen = [100.0]
    clock = LoopClock(0.01, source=lambda: frozen[0], stalled=lambda: True)
    clock.start()
    clock.advance(5.0, lambda _: None)  # would never end on a frozen /clock
    assert clock.now() == 0.0
