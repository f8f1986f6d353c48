"""The signals of a run's figures, per job: what `shelfbot report` plots and the recording shows.

Written beside report.json as `series.npz` (NumPy's compressed archive, one array per job and
signal, keys `<job>.<signal>`), so a report needs neither the simulator nor the `.rrd` file.

Per grasp-controller step (the tactile rate), on the backend clock t [s]: the signals of figure
4.21 (GraspSample: f_t [N], tau_n [N m], f_nd [N], f_n [N], c_tilde [-], omega_hat [rad/s],
modality 0/1); per arm sample: the virtual pivot joint's planned angle [rad] (the reference
the control loop streamed, 4.2). Derived here, once: the static part of the grasp force
f_n − f_nd, which is k_s f_nLS in slipping avoidance (3.50) and f_nP while pivoting (3.54);
the pivot angle the observer measured, ∫ ω̂ dt from the grasp on (3.32); the planned pivot speed.
"""

from __future__ import annotations

import io
import itertools
import zipfile
from dataclasses import dataclass, fields
from pathlib import Path

import numpy as np

from runner.exceptions import RunFolderError
from runner.execution.execution_trace import GRASP_SIGNALS, ExecutionTrace
from runner.strict_json import write_file

SERIES_FILE = "series.npz"
SEPARATOR = "."
PIVOTING = 1  # the modality of (3.54)


@dataclass(frozen=True)
class JobSeries:
    """One job's signals; grasp_t (k,) indexes the GRASP_SIGNALS arrays, arm_t (m,) the pivot."""

    grasp_t: np.ndarray
    f_t: np.ndarray
    tau_n: np.ndarray
    f_nd: np.ndarray
    f_n: np.ndarray
    c_tilde: np.ndarray
    omega_hat: np.ndarray
    modality: np.ndarray
    arm_t: np.ndarray
    pivot_planned: np.ndarray

    @classmethod
    def from_trace(cls, trace: ExecutionTrace) -> JobSeries:
        """The series of one executed job's trace."""
        # fromiter on the flattened samples: the same float conversions as np.asarray on the
        # list of tuples at a third of its cost.
        n = len(GRASP_SIGNALS)
        flat = itertools.chain.from_iterable(trace.grasp)
        grasp = np.fromiter(flat, float, count=n * len(trace.grasp)).reshape(-1, n)
        signals = {name: grasp[:, k] for k, name in enumerate(GRASP_SIGNALS)}
        return cls(
            np.asarray(trace.grasp_t, float),
            arm_t=np.asarray(trace.t, float),
            pivot_planned=np.asarray(trace.pivot, float),
            **signals,
        )

    def static_force(self, modality: int) -> np.ndarray:
        """f_n − f_nd [N] where `modality` runs, NaN elsewhere: k_s f_nLS (0, 3.50), f_nP (1, 3.54)."""
        return np.where(self.modality == modality, self.f_n - self.f_nd, np.nan)

    def pivot_measured(self) -> np.ndarray:
        """The observer's pivot angle ∫ ω̂ dt [rad] on grasp_t (trapezoid, 0 at the first step)."""
        if len(self.grasp_t) < 2:
            return np.zeros(len(self.grasp_t))
        steps = np.diff(self.grasp_t) * (self.omega_hat[1:] + self.omega_hat[:-1]) / 2
        return np.concatenate([[0.0], np.cumsum(steps)])

    def held(self) -> np.ndarray:
        """Mask over arm_t: within the grasp controller's span, where the pivot angle means one."""
        if len(self.grasp_t) == 0:
            return np.zeros(len(self.arm_t), bool)
        return (self.arm_t >= self.grasp_t[0]) & (self.arm_t <= self.grasp_t[-1])

    def pivot_held(self) -> np.ndarray:
        """The planned pivot angle [rad] on arm_t while held, NaN elsewhere (the reset after the
        release is no motion)."""
        return np.where(self.held(), self.pivot_planned, np.nan)

    def pivot_speed(self) -> np.ndarray:
        """The virtual joint's planned velocity d(pivot)/dt [rad/s] on arm_t while held, else NaN."""
        if len(self.arm_t) < 2:
            return np.zeros(len(self.arm_t))
        return np.where(self.held(), np.gradient(self.pivot_planned, self.arm_t), np.nan)


def write_series(path: Path, jobs: dict[str, JobSeries]) -> None:
    """All jobs' series into one compressed archive at path, through a temporary file and a rename."""
    arrays = {
        f"{job}{SEPARATOR}{f.name}": getattr(series, f.name)
        for job, series in jobs.items()
        for f in fields(JobSeries)
    }
    buffer = io.BytesIO()
    np.savez_compressed(buffer, **arrays)
    write_file(path, buffer.getvalue())


def read_series(path: Path) -> dict[str, JobSeries]:
    """The jobs' series of a file write_series wrote; RunFolderError when it cannot be read."""
    if not path.is_file():
        raise RunFolderError(path, "no such file (written by `shelfbot run`)")
    try:
        with np.load(path) as archive:
            arrays = {key: archive[key] for key in archive.files}
    except (OSError, ValueError, zipfile.BadZipFile) as error:
        raise RunFolderError(path, f"not a series file ({error})") from None
    return _jobs(path, arrays)


def _jobs(path: Path, arrays: dict[str, np.ndarray]) -> dict[str, JobSeries]:
    names = [f.name for f in fields(JobSeries)]
    jobs = dict.fromkeys(key.rsplit(SEPARATOR, 1)[0] for key in arrays)
    try:
        return {
            job: JobSeries(**{n: arrays[f"{job}{SEPARATOR}{n}"] for n in names}) for job in jobs
        }
    except KeyError as missing:
        raise RunFolderError(path, f"lacks the array {missing}") from None
