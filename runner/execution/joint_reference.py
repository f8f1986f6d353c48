"""Joint references the executor streams: a commanded state and planned segments as C2 splines."""

from __future__ import annotations

from bisect import bisect_right
from collections.abc import Sequence
from typing import NamedTuple

import numpy as np
from scipy.interpolate import CubicSpline

from runner.planning.segment import Segment


class CommandState(NamedTuple):
    """Commanded joint position [rad], velocity [rad/s], acceleration [rad/s^2]; shapes (n,)."""

    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray

    @staticmethod
    def at_rest(q: np.ndarray) -> CommandState:
        """Standing still at q."""
        q = np.asarray(q, float)
        return CommandState(q.copy(), np.zeros_like(q), np.zeros_like(q))


class Reference(NamedTuple):
    """One sample of a reference: the state, the modality m of (4.3) (None: leave it as it is),
    the planned pivot angle [rad] (None: unknown), and the maneuver (segment kind)."""

    state: CommandState
    modality: int | None = None
    pivot: float | None = None
    maneuver: str = ""


def spline_state(spline: CubicSpline, t: float) -> CommandState:
    """q, q', q'' of a cubic spline at t [s] from one interval lookup.

    Three CubicSpline calls (one per derivative) cost three times the lookup and checks; this is
    the same piecewise polynomial c[0] h³ + c[1] h² + c[2] h + c[3] evaluated once per sample.
    """
    return piecewise_state(spline.x, spline.c, t)


def piecewise_state(x: np.ndarray, c: np.ndarray, t: float) -> CommandState:
    """spline_state of the spline with breakpoints x (m,) [s] and coefficients c (4, m - 1, n),
    as read once off it (CubicSpline's x and c are properties that convert on every read)."""
    i = min(max(int(np.searchsorted(x, t, side="right")) - 1, 0), len(x) - 2)
    return interval_state(c[:, i], t - x[i])


def interval_state(c: np.ndarray, h: float) -> CommandState:
    """q, q', q'' at h [s] into one spline interval of coefficients c (4, n)."""
    c0, c1, c2, c3 = c
    return CommandState(
        ((c0 * h + c1) * h + c2) * h + c3,
        (3.0 * c0 * h + 2.0 * c1) * h + c2,
        6.0 * c0 * h + 2.0 * c1,
    )


class SampledSpline:
    """spline_state of a spline at min(τ, end) for the times τ [s] a loop will ask for, all
    evaluated at once: the same element-wise operations on (k, n) arrays, so the same numbers as
    one call per sample; a time not foreseen is evaluated when asked."""

    def __init__(self, spline: CubicSpline, taus: Sequence[float], end: float) -> None:
        self.spline, self.end = spline, end
        x, c = spline.x, spline.c  # c: (4, intervals, n)
        t = np.minimum(np.asarray(taus, float), end)
        i = np.minimum(np.maximum(np.searchsorted(x, t, side="right") - 1, 0), len(x) - 2)
        h = (t - x[i])[:, None]
        c0, c1, c2, c3 = c[0, i], c[1, i], c[2, i], c[3, i]
        q = ((c0 * h + c1) * h + c2) * h + c3
        qd = (3.0 * c0 * h + 2.0 * c1) * h + c2
        qdd = 6.0 * c0 * h + 2.0 * c1
        self._row = {tau: k for k, tau in enumerate(taus)}
        self._q, self._qd, self._qdd = q, qd, qdd

    def __call__(self, tau: float) -> CommandState:
        """The state at min(tau, end) [s]."""
        k = self._row.get(tau)
        if k is None:
            return spline_state(self.spline, min(tau, self.end))
        return CommandState(self._q[k], self._qd[k], self._qdd[k])


class SegmentSpline:
    """A planned segment q(t) (TOPPRA samples, starting and ending at rest) as a clamped cubic spline."""

    def __init__(self, segment: Segment) -> None:
        self.segment = segment
        t, q = _strictly_increasing(segment.t, segment.q)
        self.duration = float(t[-1])
        self.spline = CubicSpline(t, q, axis=0, bc_type="clamped") if len(t) > 1 else None
        self._x, self._c = (None, None) if self.spline is None else (self.spline.x, self.spline.c)
        # the breakpoints as floats: bisect on a list finds searchsorted's interval ~5x sooner
        self._breaks = [] if self._x is None else self._x.tolist()
        self.q_end = np.asarray(segment.q[-1], float)
        self._times = [float(x) for x in segment.t]
        self._modalities = [int(m) for m in segment.modality_samples]

    def state(self, t: float) -> CommandState:
        """State at t [s] from the segment start, held at the ends."""
        if self.spline is None or t >= self.duration:
            return CommandState.at_rest(self.q_end)
        t, breaks = max(t, 0.0), self._breaks
        i = min(max(bisect_right(breaks, t) - 1, 0), len(breaks) - 2)
        return interval_state(self._c[:, i], t - breaks[i])

    def pivot(self, t: float) -> float:
        """Planned virtual joint angle at t [s] [rad]."""
        return float(np.interp(t, self.segment.t, self.segment.pivot))

    def modality(self, t: float) -> int:
        """Per-sample modality of the segment (the 4.1 switch) at t [s]."""
        # bisect on a list: np.searchsorted + np.clip cost ~10x more for one scalar, every sample.
        return self._modalities[min(max(bisect_right(self._times, t) - 1, 0), len(self._times) - 1)]


def _strictly_increasing(t: np.ndarray, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Drop samples whose time does not increase (TOPPRA appends the exact duration)."""
    keep = np.r_[True, np.diff(t) > 1e-9]
    return np.asarray(t, float)[keep], np.asarray(q, float)[keep]


class PlannedPath:
    """Segments of one request R_i played one after the other: q̂_i(t), with m_ij per segment."""

    def __init__(self, segments: Sequence[Segment]) -> None:
        self.splines = [SegmentSpline(s) for s in segments]
        self.starts = np.r_[0.0, np.cumsum([s.duration for s in self.splines])]
        self.duration = float(self.starts[-1])
        self._starts = self.starts.tolist()

    def index(self, t: float) -> int:
        """Segment playing at t [s]."""
        return min(max(bisect_right(self._starts, t) - 1, 0), len(self.splines) - 1)

    def __call__(self, t: float) -> Reference:
        """Reference at t [s] from the request start (held at the last sample afterwards)."""
        i = self.index(t)
        spline, local = self.splines[i], t - self.starts[i]
        return Reference(
            spline.state(local), spline.modality(local), spline.pivot(local), spline.segment.kind
        )
