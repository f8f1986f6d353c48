"""A planned trajectory segment q_ri(t) with its slipping-control modality m_ri (4.2)-(4.3)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

SLIPPING_AVOIDANCE = 0
PIVOTING = 1


@dataclass(frozen=True, eq=False)
class Segment:
    """Timed joint trajectory: t (m,) [s], q (m, n) [rad] (n arm joints), pivot (m,) virtual joint [rad].

    modality: m_ri of (4.3) for the whole segment (0 slipping avoidance, 1 pivoting);
    modality_samples (n,): per-sample modality (the 4.1 modality switch); kind names the maneuver.
    """

    kind: str
    t: np.ndarray
    q: np.ndarray
    pivot: np.ndarray
    modality: int
    modality_samples: np.ndarray
    planning_time: float

    @property
    def duration(self) -> float:
        """Execution time [s]."""
        return float(self.t[-1]) if len(self.t) else 0.0

    @property
    def length(self) -> float:
        """Joint-space path length [rad]."""
        return (
            float(np.sum(np.linalg.norm(np.diff(self.q, axis=0), axis=1)))
            if len(self.q) > 1
            else 0.0
        )

    @property
    def q_end(self) -> np.ndarray:
        """Last arm configuration (n,) [rad]."""
        return self.q[-1]

    @property
    def pivot_end(self) -> float:
        """Last virtual joint angle [rad]."""
        return float(self.pivot[-1])

    def to_dict(self, samples: bool = True) -> dict:
        """JSON-ready summary (with samples if asked)."""
        out = {
            "kind": self.kind,
            "modality": int(self.modality),
            "duration": self.duration,
            "length": self.length,
            "planning_time": self.planning_time,
            "pivot_start": float(self.pivot[0]),
            "pivot_end": self.pivot_end,
        }
        if samples:
            out |= {
                "t": self.t.tolist(),
                "q": self.q.tolist(),
                "pivot": self.pivot.tolist(),
                "modality_samples": self.modality_samples.astype(int).tolist(),
            }
        return out


def constant_segment(
    kind: str, t: np.ndarray, q: np.ndarray, pivot: np.ndarray, modality: int, planning_time: float
) -> Segment:
    """A segment whose modality holds on every sample."""
    return Segment(kind, t, q, pivot, modality, np.full(len(t), modality, dtype=int), planning_time)
