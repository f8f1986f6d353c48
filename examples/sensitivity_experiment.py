"""Sensitivity to the friction coefficient, section 4.1.1: μ under-estimated → no pivot, over-estimated → drop.

    .venv/bin/python examples/sensitivity_experiment.py --out DIR

The thesis: with μ = 0.25 instead of 0.9 (72 % under) "the gripper pivoting was not executed
properly, such that the object did not rotate"; with 0.85 instead of 0.72 (18 % over) "a grasping
force that was too low, making the object slip out of the fingers". Under-estimated μ means the
controller believes friction weaker, so f_nP = k_s f_t / μ (3.54) and f_nLS grow: too much force to
pivot. Only the controller-side `mu` of an example product YAML changes (examples/objects/*_mu_*.yaml),
never the simulator's truth. Each case is one task under examples/tasks/sensitivity/, run in its own
simulator; the run outcome must name the failure. The thesis states neither object D's size, mass
and grasp nor how long or fast its gripper pivot turned (4.1.1); our 0.4 rad pivot takes 1 s, too short
for the box to slide out at +18 % mu, so the cracker cases are also run with the pivot slowed to
0.05 rad/s (~8 s, task `planner: pivot_speed`). Writes DIR/metrics.json.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import NamedTuple

sys.path.insert(0, str(Path(__file__).resolve().parent))
import numpy as np  # noqa: E402
from experiment_run import (
    ExampleRun,
    PlantProbe,
    command_line,
    execute,
    load,
    modality_sequences,  # noqa: E402
    run_selected,
)

GRAVITY = 9.81  # [m/s^2]


class Case(NamedTuple):
    """One μ case: its task, the thesis' expected outcome (None: success, else the failure kind)."""

    name: str
    task: str
    expected: str | None


CASES = (
    Case("pa_correct_mu", "sensitivity/pa_correct_mu.yaml", None),
    Case("pa_mu_under_72", "sensitivity/pa_mu_under.yaml", "pivot_not_happened"),
    Case("cracker_correct_mu", "sensitivity/cracker_correct_mu.yaml", None),
    Case("cracker_mu_over_18", "sensitivity/cracker_mu_over.yaml", "object_dropped"),
    # The same two with the gripper pivot slowed to 0.05 rad/s (~8 s): the thesis states no pivot speed.
    Case("cracker_correct_mu_slow_pivot", "sensitivity/cracker_correct_mu_slow_pivot.yaml", None),
    Case(
        "cracker_mu_over_18_slow_pivot",
        "sensitivity/cracker_mu_over_slow_pivot.yaml",
        "object_dropped",
    ),
)


def carried(run: ExampleRun) -> dict:
    """The plant's truth while the product hung in the fingers before release: least grasp force [N],
    largest in-hand slide of the grasp point [m] and turn [rad] from where the fingers first held it."""
    stages = run.result.outcomes[0].stages
    end = next(
        (s["start"] for s in stages if s["name"] == "release"), stages[-1]["end"] if stages else 0.0
    )
    s = run.backend.series()
    held = s[(s[:, 0] < end) & ~np.isnan(s[:, 1]) & (s[:, 5] == 0)]
    if len(held) == 0:
        return {}
    slide = np.hypot(held[:, 1] - held[0, 1], held[:, 2] - held[0, 2])
    return {
        "min_f_n": float(held[:, 4].min()),
        "mean_f_n": float(held[:, 4].mean()),
        "max_slide": float(slide.max()),
        "max_turn": float(np.abs(held[:, 3] - held[0, 3]).max()),
    }


def during_pivots(run: ExampleRun, product) -> list[dict]:
    """The plant's truth over each checked pivot: pad force [N] against the force at which 2 mu f_n just
    carries the hanging weight [N] (the translational slip threshold), and how far the grasp point slid [m]."""
    s = run.backend.series()
    threshold = product.sim.mass * GRAVITY / (2.0 * product.sim.mu)
    out = []
    for pivot in run.result.outcomes[0].metrics.get("pivots", []):
        inside = s[(s[:, 0] >= pivot["start"]) & (s[:, 0] <= pivot["end"]) & ~np.isnan(s[:, 1])]
        if len(inside) == 0:
            continue
        slide = float(np.hypot(inside[-1, 1] - inside[0, 1], inside[-1, 2] - inside[0, 2]))
        out.append(
            {
                "duration": pivot["end"] - pivot["start"],
                "f_n_median": float(np.median(inside[:, 4])),
                "f_n_min": float(inside[:, 4].min()),
                "slip_threshold_f_n": threshold,
                "slide": slide,
                "slide_rate": slide / max(pivot["end"] - pivot["start"], 1e-9),
            }
        )
    return out


def run_case(case: Case, out: Path) -> dict:
    """Plan and execute one case; what the run reported and whether it is the thesis' outcome."""
    loaded = load(case.task)
    run = execute(loaded, out / "runs" / case.name, wrap=PlantProbe)
    outcome, job = run.result.outcomes[0], run.plan.jobs[0]
    product = loaded.products[job.product]
    return {
        "task": case.task,
        "product": job.product,
        "mu_controller": product.mu,
        "mu_true": product.sim.mu,
        "mu_error": product.mu / product.sim.mu - 1.0,
        "requests": {r: s["modalities"] for r, s in modality_sequences(job).items()},
        "expected": case.expected or "success",
        "outcome": outcome.status,
        "failure": outcome.failure,
        "message": outcome.message,
        "details": outcome.details,
        "pivots": outcome.metrics.get("pivots", []),
        "max_f_n": outcome.metrics.get("max_f_n"),
        "drops": run.drops(),
        "plant_while_held": carried(run),
        "plant_during_pivots": during_pivots(run, product),
        "as_thesis": (outcome.failure == case.expected) if case.expected else outcome.success,
        "planning_wall": run.planning_wall,
        "execution_wall": run.execution_wall,
    }


def line(name: str, m: dict) -> str:
    """One case for a person."""
    return (
        f"{name}: mu {m['mu_controller']} (truth {m['mu_true']}, {m['mu_error']:+.0%}) -> "
        f"{m['outcome']} {m['failure'] or ''} (thesis: {m['expected']}) as_thesis={m['as_thesis']}"
    )


def main(out: Path, only: list[str] | None = None) -> dict:
    """Run the cases (all, or the named ones) and write DIR/metrics.json."""
    return run_selected(CASES, run_case, out, only, line)


if __name__ == "__main__":
    command_line(main, __doc__, [c.name for c in CASES])
