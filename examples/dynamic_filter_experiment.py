"""The dynamic slipping-avoidance filter C_d (3.52): the thesis' gains against the author's deployed filter.

    .venv/bin/python examples/dynamic_filter_experiment.py --out DIR [--only thesis deployed]

Runs the shipped task tasks/refill.yaml once per filter (the `close` stage's `dynamic_filter`
param; everything else as shipped) and reads what it costs and buys with the cell's sensor
noise: the force commanded while the product still rests on the tray after the close (the
pads carry nothing, so anything above f_min is C_d amplifying the noise of ω̂), and the plant's
in-hand turn during the lift and the force commanded while carrying it up (5 cm/s, nearly static:
what exceeds k_s f_nLS is C_d). Writes DIR/metrics.json.
"""

from __future__ import annotations

import dataclasses
import sys
from pathlib import Path
from typing import NamedTuple

sys.path.insert(0, str(Path(__file__).resolve().parent))
import numpy as np  # noqa: E402
from experiment_run import ExampleRun, PlantProbe, command_line, execute, load, run_selected  # noqa: E402

from runner.config import LoadedTask  # noqa: E402

TASK = Path(__file__).resolve().parent.parent / "tasks" / "refill.yaml"
CLOSE_SKILL = "slipping_avoidance"


class Case(NamedTuple):
    """One filter: its name, the value of the close stage's `dynamic_filter`."""

    name: str
    dynamic_filter: str


CASES = (Case("thesis", "thesis"), Case("deployed", "deployed"))


class CommandProbe(PlantProbe):
    """The plant probe that also keeps every grasp-force set-point with its time [s], [N]."""

    def __init__(self, backend) -> None:
        super().__init__(backend)
        self.commands: list[tuple[float, float]] = []

    def command_grasp_force(self, f_n: float) -> None:
        """Forward the set-point [N] and remember it."""
        self.commands.append((self.backend.time(), float(f_n)))
        self.backend.command_grasp_force(f_n)


def _filtered(step, dynamic_filter: str):
    """A step with every close stage's C_d the named filter (explicit gains dropped); a
    fallback's or retry's stages too."""
    for kind in ("fallback", "retry"):
        if hasattr(step, kind):
            inner = [_filtered(s, dynamic_filter) for s in getattr(step, kind)]
            return step.model_copy(update={kind: inner})
    if step.skill != CLOSE_SKILL:
        return step
    params = {k: v for k, v in step.params.items() if k not in ("k_d", "p_d", "z_d")}
    return step.model_copy(update={"params": {**params, "dynamic_filter": dynamic_filter}})


def with_filter(loaded: LoadedTask, dynamic_filter: str) -> LoadedTask:
    """The task with its close stage's C_d replaced by the named filter (explicit gains dropped)."""
    stages = tuple(_filtered(step, dynamic_filter) for step in loaded.pipeline.stages)
    return dataclasses.replace(
        loaded, pipeline=loaded.pipeline.model_copy(update={"stages": stages})
    )


def window(stages: list[dict], name: str) -> tuple[float, float]:
    """Backend-clock interval [s] of the named stage of a job."""
    stage = next(s for s in stages if s["name"] == name)
    return stage["start"], stage["end"]


def job_numbers(run: ExampleRun, outcome) -> dict:
    """Per job: commanded force [N] at rest after the close, and the in-hand turn [rad] over the lift."""
    commands = np.array(run.backend.commands).reshape(-1, 2)
    series = run.backend.series()
    close, lift = window(outcome.stages, "close"), window(outcome.stages, "lift")
    resting = commands[
        (commands[:, 0] > close[1] - 0.4) & (commands[:, 0] <= close[1])
    ]  # the settle hold
    lifting = series[
        (series[:, 0] >= lift[0]) & (series[:, 0] <= lift[1]) & ~np.isnan(series[:, 3])
    ]
    turn = float(np.abs(lifting[:, 3] - lifting[0, 3]).max()) if len(lifting) else None
    carried = commands[(commands[:, 0] > 0.5 * (lift[0] + lift[1])) & (commands[:, 0] <= lift[1])]
    return {
        "status": outcome.status,
        "failure": outcome.failure,
        "failed_stage": failed_stage(outcome),
        "rest_force_median": float(np.median(resting[:, 1])),
        "rest_force_max": float(resting[:, 1].max()),
        "lift_force_median": float(np.median(carried[:, 1])),
        "lift_force_max": float(carried[:, 1].max()),
        "lift_turn_max": turn,
    }


def failed_stage(outcome) -> str | None:
    """The stage a failed job ended in."""
    return (
        next((s["name"] for s in outcome.stages if s["status"] != "done"), None)
        if not outcome.success
        else None
    )


def run_case(case: Case, out: Path) -> dict:
    """Run refill with one filter; per-job numbers and their summary."""
    run = execute(
        with_filter(load(TASK), case.dynamic_filter), out / "runs" / case.name, wrap=CommandProbe
    )
    jobs = {o.job: job_numbers(run, o) for o in run.result.outcomes if o.stages}
    values = lambda key: [j[key] for j in jobs.values() if j[key] is not None]  # noqa: E731
    return {
        "dynamic_filter": case.dynamic_filter,
        "succeeded": sum(o.success for o in run.result.outcomes),
        "jobs_total": len(run.result.outcomes),
        "jobs": jobs,
        "rest_force_median": float(np.median(values("rest_force_median"))),
        "rest_force_max": max(values("rest_force_max")),
        "lift_turn_max": max(values("lift_turn_max")),
        "lift_force_median": float(np.median(values("lift_force_median"))),
        "lift_force_max": max(values("lift_force_max")),
    }


def line(name: str, m: dict) -> str:
    """One filter for a person."""
    return (
        f"{name}: {m['succeeded']}/{m['jobs_total']} jobs, force at rest median {m['rest_force_median']:.2f} N "
        f"max {m['rest_force_max']:.2f} N; carried (second half of the lift) median {m['lift_force_median']:.2f} N "
        f"max {m['lift_force_max']:.2f} N; in-hand turn during lift max {m['lift_turn_max']:.4f} rad"
    )


def main(out: Path, only: list[str] | None = None) -> dict:
    """Run the filters (all, or the named ones) and write DIR/metrics.json."""
    return run_selected(CASES, run_case, out, only, line)


if __name__ == "__main__":
    command_line(main, __doc__, [c.name for c in CASES])
