"""`shelfbot report RUN_DIR`: a run's figures as PNG files and a short summary for a person.

One figure per executed job, drawn like the thesis' figures 3.7 and 4.6 from the run's series
file (runner.execution.run_series) and its report.json: the grasp force f_n with its static
part k_s f_nLS (3.50) and the pivoting force f_nP (3.54) and the friction f_t [N]; the observed
slip rate ω̂ (3.32) [rad/s]; the pivot angle planned against the observer's ∫ ω̂ dt and the end
of each checked pivot [rad]; the virtual pivot joint's planned speed [rad/s] (4.2). Stage
boundaries are the vertical lines, pivoting the shaded spans.
"""

from __future__ import annotations

import io
import json
from dataclasses import dataclass
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only: no display needed, none opened

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from runner.config.issue_report import display_path  # noqa: E402
from runner.exceptions import RunFolderError  # noqa: E402
from runner.execution.run_series import PIVOTING, JobSeries, read_series  # noqa: E402
from runner.strict_json import write_file  # noqa: E402

FIGURES = "figures"
TRUTH_NOTE = "ω truth: the backend exposes none to the runner"


@dataclass(frozen=True)
class RunFigures:
    """What `shelfbot report` made: the PNG files, one per job, and the summary lines."""

    figures: tuple[Path, ...]
    summary: str


def read_report(run_dir: Path) -> dict:
    """report.json of an executed run; RunFolderError naming what is missing or wrong."""
    path = run_dir / "report.json"
    if not run_dir.is_dir():
        raise RunFolderError(run_dir, "not a folder (give a run folder, e.g. runs/<timestamp>)")
    try:
        report = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise RunFolderError(path, "no such file: not a run folder") from None
    except (OSError, ValueError) as error:
        raise RunFolderError(path, f"cannot be read as JSON ({error})") from None
    if report.get("kind") != "run":
        why = f"a {report.get('kind', 'unknown')!r} report; figures need `shelfbot run` (executed)"
        raise RunFolderError(path, why)
    return report


def render(run_dir: Path) -> RunFigures:
    """Write RUN_DIR/figures/<job>.png for every executed job; the files and the summary."""
    report = read_report(run_dir)
    series = read_series(run_dir / report.get("series", "series.npz"))
    (run_dir / FIGURES).mkdir(exist_ok=True)
    paths = []
    for job in report.get("jobs", []):
        if job["job"] in series:
            paths.append(_save(_figure(job, series[job["job"]]), run_dir / FIGURES, job["job"]))
    return RunFigures(tuple(paths), summary(report, series))


def _save(figure: plt.Figure, folder: Path, name: str) -> Path:
    """The figure as folder/name.png, written whole or not at all."""
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=110)
    plt.close(figure)
    return write_file(folder / f"{name}.png", buffer.getvalue())


def _figure(job: dict, s: JobSeries) -> plt.Figure:
    """The four stacked panels of one job, sharing the time axis [s]."""
    figure, axes = plt.subplots(4, 1, figsize=(9, 10), sharex=True)
    figure.suptitle(f"{job['job']} ({job['product']}, grasp {job['grasp']}): {job['status']}")
    _forces(axes[0], s)
    _slip(axes[1], s)
    _pivot(axes[2], s, job)
    _speed(axes[3], s)
    for ax in axes:
        _decorate(ax, s, job)
    if len(s.grasp_t):  # the grasp, a second either side, as the thesis' figures frame it
        axes[-1].set_xlim(s.grasp_t[0] - 1.0, s.grasp_t[-1] + 1.0)
    axes[-1].set_xlabel("time [s]")
    figure.tight_layout()
    return figure


def _forces(ax: plt.Axes, s: JobSeries) -> None:
    ax.plot(s.grasp_t, s.f_n, label="f_n commanded")
    ax.plot(s.grasp_t, s.static_force(0), "--", label="k_s f_nLS (3.50)")
    ax.plot(s.grasp_t, s.static_force(PIVOTING), "--", label="f_nP (3.54)")
    ax.plot(s.grasp_t, s.f_t, ":", label="f_t friction")
    ax.set_ylabel("force [N]")


def _slip(ax: plt.Axes, s: JobSeries) -> None:
    ax.plot(s.grasp_t, s.omega_hat, label="ω̂ observed (3.32)")
    ax.set_ylabel("slip rate [rad/s]")
    ax.text(0.01, 0.04, TRUTH_NOTE, transform=ax.transAxes, fontsize=7, color="0.4")


def _pivot(ax: plt.Axes, s: JobSeries, job: dict) -> None:
    ax.plot(s.arm_t, s.pivot_held(), label="planned")
    ax.plot(s.grasp_t, s.pivot_measured(), label="measured ∫ω̂ dt")
    pivots = job.get("metrics", {}).get("pivots") or []
    if pivots:
        ends = [p["end"] for p in pivots]
        at = [_value_at(s.arm_t, s.pivot_planned, p["start"]) for p in pivots]
        turned = [
            a + np.sign(_value_at(s.arm_t, s.pivot_planned, p["end"]) - a) * p["observed"]
            for a, p in zip(at, pivots)
        ]
        ax.plot(ends, turned, "k^", label="turn from the pads' torque")
    ax.set_ylabel("pivot angle [rad]")


def _speed(ax: plt.Axes, s: JobSeries) -> None:
    ax.plot(s.arm_t, s.pivot_speed(), label="virtual joint, planned")
    ax.set_ylabel("pivot speed [rad/s]")


def _value_at(t: np.ndarray, values: np.ndarray, time: float) -> float:
    return float(np.interp(time, t, values)) if len(t) else 0.0


def _decorate(ax: plt.Axes, s: JobSeries, job: dict) -> None:
    """Stage boundaries, pivoting shaded, the legend."""
    for stage in job.get("stages", []):
        ax.axvline(stage["start"], color="0.85", linewidth=0.8, zorder=0)
    pivoting = s.modality == PIVOTING
    if pivoting.any():
        ax.fill_between(
            s.grasp_t,
            0,
            1,
            where=pivoting,
            color="orange",
            alpha=0.12,
            transform=ax.get_xaxis_transform(),
            label="pivoting",
        )
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper right")


def summary(report: dict, series: dict[str, JobSeries]) -> str:
    """A few lines for a person: the outcome, then per job its status and the peaks."""
    jobs = report.get("jobs", [])
    done = sum(j["status"] == "success" for j in jobs)
    task = display_path(Path(report.get("task", "?")))
    lines = [f"{task}: {done}/{len(jobs)} jobs succeeded"]
    for job in jobs:
        lines.append(f"  {job['job']}: {job['status']}" + _peaks(series.get(job["job"])))
    clocks = report.get("clocks", {})
    lines.append(f"  simulated {clocks.get('sim_time', 0.0):.1f} s")
    return "\n".join(lines)


def _peaks(s: JobSeries | None) -> str:
    if s is None or len(s.grasp_t) == 0:
        return ", no grasp recorded"
    held = s.pivot_planned[s.held()]
    turn = float(np.ptp(held)) if len(held) else 0.0
    return (
        f", peak f_n {np.max(s.f_n):.2f} N, peak |ω̂| {np.max(np.abs(s.omega_hat)):.3f} rad/s, "
        f"planned pivot range {turn:.2f} rad while held"
    )
