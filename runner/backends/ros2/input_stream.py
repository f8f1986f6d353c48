"""One input topic: its latest message, when it came (wall clock), and the watchdog over it.

The backend's watchdog (Ros2Backend.fault) judges a stream stale from its timeout [s] and the
latest message's age; it reports a fault naming the stream (the job ends as "backend_fault").
"""

from __future__ import annotations

import time

from cyclonedds.sub import DataReader

from runner.backends.ros2.participant import take


class InputStream:
    """The latest sample of one reader, its arrival time [s, time.monotonic] and a count."""

    def __init__(self, name: str, reader: DataReader, timeout: float) -> None:
        self.name, self.reader, self.timeout = name, reader, timeout
        self.latest: object | None = None
        self.received_at = float("-inf")
        self.count = 0
        self.listeners: list = []  # called with each new message (the bag recorder)

    def poll(self) -> object | None:
        """Take whatever arrived; the latest message (None before the first)."""
        for message in take(self.reader):
            self.latest, self.received_at = message, time.monotonic()
            self.count += 1
            for listener in self.listeners:
                listener(self.name, message)
        return self.latest

    def age(self) -> float:
        """Seconds since the latest message arrived [s] (inf before the first)."""
        return time.monotonic() - self.received_at
