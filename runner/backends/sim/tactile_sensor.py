"""A SUNTouch force/tactile fingertip (appendix B): 6-axis wrench at 500 Hz, noisy, with drifting bias.

The sensor frame `tactile_<finger>` has its origin at the pad centre and its z-axis along
the normal load (from the object into the pad); x is the grasp frame's x. What it reports
is the wrench the object applies to the pad, read through a calibration error (gains,
cross-talk, an offset origin: `TactileParams.reading_matrix`), plus white Gaussian noise and a bias that
drifts as an Ornstein-Uhlenbeck process (bounded, unlike a pure random walk, as a
re-zeroed real sensor is over an experiment).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from runner.api.observations import FINGERS, FingerWrench
from runner.backends.sim.exceptions import SimParameterError

# True loads (2, 6) in the sensor frames, a function giving them (called only when read), or None.
Loads = np.ndarray | Callable[[], np.ndarray] | None

BIAS_TIME_CONSTANT = 30.0  # [s] correlation time of the bias drift
DRAW_BATCH = 500  # samples whose noise is drawn at once (one second at 500 Hz)


@dataclass(frozen=True)
class TactileParams:
    """rate [Hz]; force_noise [N] and torque_noise [N m] standard deviations; bias_drift [N/sqrt(s)]
    intensity of the force bias drift (the torque bias drifts in the torque/force noise ratio);
    the calibration error: force_gain, torque_gain [-], cross_talk [-] (share of each force
    (torque) axis read on the other two), origin_offset [m] (3,) of the calibrated origin off the
    pad centre in the sensor frame. The defaults are an ideal sensor."""

    rate: float = 500.0
    force_noise: float = 0.02
    torque_noise: float = 2e-4
    bias_drift: float = 0.005
    force_gain: float = 1.0
    torque_gain: float = 1.0
    cross_talk: float = 0.0
    origin_offset: tuple[float, float, float] = (0.0, 0.0, 0.0)

    def __post_init__(self) -> None:
        if not self.rate > 0 or min(self.force_noise, self.torque_noise, self.bias_drift) < 0:
            raise SimParameterError("tactile rate must be > 0 and noises >= 0", self)
        if not (self.force_gain > 0 and self.torque_gain > 0 and self.cross_talk >= 0):
            raise SimParameterError("tactile gains must be > 0 and cross_talk >= 0", self)

    @staticmethod
    def from_truth(truth) -> TactileParams:
        """From a cell's `sim.tactile:` block (runner.config.cell_sim.TactileTruth)."""
        return TactileParams(
            truth.rate,
            truth.force_noise,
            truth.torque_noise,
            truth.bias_drift,
            truth.force_gain,
            truth.torque_gain,
            truth.cross_talk,
            tuple(truth.origin_offset),
        )

    def reading_matrix(self) -> np.ndarray:
        """A with reading = A load (noise-free) for a load (force [N], torque [N m]). Shape (6, 6).

        Gains times (I + cross-talk off the diagonal) per block; the torque about the offset
        origin d is tau - d x f, so the force block feeds the torque by -skew(d).
        """
        mix = np.eye(3) + self.cross_talk * (np.ones((3, 3)) - np.eye(3))
        dx, dy, dz = self.origin_offset
        skew = np.array([[0.0, -dz, dy], [dz, 0.0, -dx], [-dy, dx, 0.0]])
        A = np.zeros((6, 6))
        A[:3, :3] = self.force_gain * mix
        A[3:, 3:] = self.torque_gain * mix
        A[3:, :3] = -self.torque_gain * skew
        return A


_LEFT_AT_ZERO = np.eye(4)  # the left finger's sensor frame at a zero opening, (4, 4)
_RIGHT_AT_ZERO = np.diag([1.0, -1.0, -1.0, 1.0])  # the right finger's (y, z flipped)


def T_grasp_tactile(finger: str, width: float) -> np.ndarray:
    """Sensor frame of `finger` in the grasp frame for an opening `width` [m]. Shape (4, 4).

    The left finger sits on the grasp frame's +z side (the URDF's left finger opens along +z_grasp).
    A copy of the finger's frame with the offset written in: building the (4, 4) from nested
    lists cost 4x more, four times per grasp-control sample.
    """
    if finger == "left":
        T = _LEFT_AT_ZERO.copy()
        T[2, 3] = width / 2.0
    else:
        T = _RIGHT_AT_ZERO.copy()
        T[2, 3] = -width / 2.0
    return T


def pad_loads_in_tactile(friction_on_object: np.ndarray, f_n: tuple[float, float]) -> np.ndarray:
    """Wrench the object applies to each pad, in that finger's sensor frame. Shape (2, 6): rows
    (left, right), columns force [N] then torque [N m].

    friction_on_object (2, 3): (f_x, f_y, tau_z) each pad applies to the object, in G; f_n the
    pads' normal forces [N] (left, right); the load on
    a pad is its reaction, and T_grasp_tactile turns G into the sensor frame (y, z flip on the right).
    """
    (lx, ly, lt), (rx, ry, rt) = np.asarray(friction_on_object, dtype=float).tolist()
    return np.array([[-lx, -ly, f_n[0], 0.0, 0.0, -lt], [-rx, ry, f_n[1], 0.0, 0.0, rt]])


class TactileSensors:
    """The two fingertip sensors (rows in FINGERS order), each with its own noise and bias."""

    def __init__(self, params: TactileParams, rng: np.random.Generator) -> None:
        self.params, self.rng = params, rng
        self.frames = tuple(f"tactile_{f}" for f in FINGERS)
        self._bias = np.zeros((2, 6))  # [N, N, N, N m, N m, N m] per finger, see `bias`
        self._noise = np.array([params.force_noise] * 3 + [params.torque_noise] * 3)
        self._A_T = params.reading_matrix().T  # loads (2, 6) @ A^T: the calibration error
        ratio = params.torque_noise / params.force_noise if params.force_noise > 0 else 0.0
        dt = 1.0 / params.rate
        self._decay = math.exp(-dt / BIAS_TIME_CONSTANT)
        self._drift_step = params.bias_drift * math.sqrt(dt) * np.array([1.0] * 3 + [ratio] * 3)
        self._last: dict[str, FingerWrench] | None = {
            f: FingerWrench(np.zeros(3), np.zeros(3), frame, 0.0)
            for f, frame in zip(FINGERS, self.frames)
        }
        self._reading, self._time = np.zeros((2, 6)), 0.0  # the latest sample, (2, 6) and [s]
        self._drift = self._white = np.zeros((0, 2, 6))  # scaled draws of the samples to come
        self._next = 0
        self._applied = 0  # draws [0, _applied) of the batch have moved the bias
        self._loads: Loads = None  # the latest sample's true loads, (2, 6), or their source

    def _draw_batch(self) -> None:
        """The next DRAW_BATCH samples' draws at once: the generator yields the very numbers that
        DRAW_BATCH calls of (2, 12) would (it fills arrays in order), and nothing else draws from it."""
        self._catch_up()  # the samples of the batch ending have all moved the bias
        draws = self.rng.standard_normal((DRAW_BATCH, 2, 12))
        self._drift, self._white = self._drift_step * draws[..., :6], self._noise * draws[..., 6:]
        self._next = self._applied = 0

    def sample(self, time: float, loads: Loads) -> dict[str, FingerWrench]:
        """New readings at `time` [s] of the true loads (2, 6) in the sensor frames (None: none)."""
        self.record(time, loads)
        return self.last

    def record(self, time: float, loads: Loads) -> None:
        """sample() without forming the readings: `last` forms them when asked for.

        loads may be a function giving them: it is called only if this sample is read.

        Only the latest reading is ever seen, so a sample just takes its draws; the bias drift of
        the samples since the last look is applied, sample by sample, when `bias` or `last` is
        read next (the same operations in the same order as applying it here).
        """
        if self._next == len(self._drift):
            self._draw_batch()
        self._next += 1
        self._time, self._loads, self._last = time, loads, None

    def _catch_up(self) -> None:
        """Apply the bias drift of the samples recorded but not yet applied."""
        bias, decay = self._bias, self._decay
        for drift in self._drift[self._applied : self._next]:
            bias *= decay
            bias += drift
        self._applied = self._next

    @property
    def bias(self) -> np.ndarray:
        """The drifting bias at the latest sample [N, N, N, N m, N m, N m] per finger, (2, 6)."""
        self._catch_up()
        return self._bias

    def _form_reading(self) -> np.ndarray:
        """The latest sample's reading (2, 6): its white noise, the bias, the read true loads."""
        reading = self._white[self._next - 1].copy()
        reading += self.bias
        loads = self._loads() if callable(self._loads) else self._loads
        if loads is not None:
            reading += loads @ self._A_T
        return reading

    @property
    def last(self) -> dict[str, FingerWrench]:
        """The latest readings by finger, formed when first asked for: with nothing in the loop
        reading the fingers (a free motion) most samples are never looked at."""
        if self._last is None:
            if self._next > 0:  # else no sample yet: the zero reading
                self._reading = self._form_reading()
            r, t = self._reading, self._time
            self._last = {
                f: FingerWrench(r[i, :3], r[i, 3:], self.frames[i], t)
                for i, f in enumerate(FINGERS)
            }
        return self._last
