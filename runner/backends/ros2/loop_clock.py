"""The backend's clock on a ROS 2 cell, with the control loop kept at its deadlines.

The time source is the system clock (time.time, the epoch ROS 2 stamps with) or a simulator's
/clock (ROS 2's use_sim_time). `advance(duration)` waits until the next deadline (the previous
one + duration), not for `duration` from now, so the work done between ticks does not slow the
loop down; a tick that starts more than `tolerance` [s] after its deadline is late: counted
(with how late) and the deadlines re-based on now. A `stalled()` source (a /clock that stopped)
ends the wait early: the watchdog then names the silent stream.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

POLL = 0.0005  # [s] between looks at the source while waiting


@dataclass(frozen=True)
class LoopStats:
    """Ticks of the control loop, how many were late and by how much at most [s]."""

    ticks: int
    late: int
    worst_lateness: float
    tolerance: float


class LoopClock:
    """Seconds since `start()` [s] on `source`; deadlines for the control loop."""

    def __init__(
        self,
        tolerance: float,
        source: Callable[[], float] = time.time,
        stalled: Callable[[], bool] = lambda: False,
    ) -> None:
        self.tolerance = tolerance  # a tick later than this past its deadline is late [s]
        self.source, self.stalled = source, stalled
        self.t0 = source()
        self._deadline = 0.0
        self.ticks = self.late = 0
        self.worst = 0.0

    def start(self) -> None:
        """Time zero is now."""
        self.t0, self._deadline = self.source(), 0.0

    def now(self) -> float:
        """Seconds since start [s]."""
        return self.source() - self.t0

    def since_start(self, t: float) -> float:
        """Source time `t` [s] (a message's stamp) on this clock [s]."""
        return t - self.t0

    def advance(self, duration: float, while_waiting: Callable[[float], None]) -> None:
        """Wait until the next deadline; `while_waiting(now)` runs about every POLL seconds."""
        self._deadline += max(duration, 0.0)
        lateness = self.now() - self._deadline
        self.ticks += 1
        if lateness > self.tolerance:
            self.late += 1
            self.worst = max(self.worst, lateness)
            self._deadline = self.now()
        while self._deadline - self.now() > 0 and not self.stalled():
            while_waiting(self.now())
            time.sleep(POLL)

    def stats(self) -> LoopStats:
        """The counts so far."""
        return LoopStats(self.ticks, self.late, self.worst, self.tolerance)
