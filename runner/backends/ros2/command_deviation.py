"""How far the replay's commands are from the ones the recorded run sent, per command stream.

A deviation is the largest absolute difference of one command's values from the recorded
command it stands for [rad for set-points, N for a force, m/s for a finger speed]. A command
with no recorded counterpart (the bag ended, or the recorded run never sent one) is counted
as unmatched; a recorded command that holds no comparable value (velocities) as not compared.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

TOLERANCE = 1e-9  # a deviation this small is the same command (float round-trips)


@dataclass
class StreamDeviation:
    """The deviations of one command stream so far."""

    compared: int = 0
    unmatched: int = 0
    largest: float = 0.0
    total: float = 0.0
    first_above: int | None = None  # which command (1, 2, ...) first deviated above TOLERANCE

    def report(self) -> dict[str, object]:
        """Counts, the largest and the mean deviation (None before the first comparison)."""
        mean = self.total / self.compared if self.compared else None
        return {
            "compared": self.compared,
            "unmatched": self.unmatched,
            "max_deviation": self.largest if self.compared else None,
            "mean_deviation": mean,
            "first_command_deviating": self.first_above,
        }


@dataclass
class CommandDeviation:
    """Per topic, the replayed commands against the recorded ones."""

    streams: dict[str, StreamDeviation] = field(default_factory=dict)

    def _of(self, topic: str) -> StreamDeviation:
        return self.streams.setdefault(topic, StreamDeviation())

    def compare(self, topic: str, sent, recorded) -> None:
        """Compare a command's values with the recorded ones (None: no counterpart)."""
        stream = self._of(topic)
        if recorded is None:
            stream.unmatched += 1
            return
        d = float(np.max(np.abs(np.atleast_1d(sent) - np.atleast_1d(recorded))))
        stream.compared += 1
        stream.largest, stream.total = max(stream.largest, d), stream.total + d
        if d > TOLERANCE and stream.first_above is None:
            stream.first_above = stream.compared + stream.unmatched

    def unmatched(self, topic: str) -> None:
        """A command with no recorded counterpart."""
        self._of(topic).unmatched += 1

    def report(self) -> dict[str, dict[str, object]]:
        """Each topic's counts and deviations."""
        return {topic: s.report() for topic, s in self.streams.items()}
