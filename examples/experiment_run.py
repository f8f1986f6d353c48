"""What the chapter-4 examples share: load an example task, plan it, run it on the simulator, read the plant.

Only the public pipeline: a task YAML under examples/tasks/ is loaded and validated, planned by
`plan_task` and executed by `run_task` on the embedded simulator. The simulator is kept (`backend`)
so an example can read what the physics did (its "place" and "drop" events, the object in the fingers).
"""

from __future__ import annotations

import argparse
import dataclasses
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import NamedTuple

import numpy as np

from runner import strict_json
from runner.backends.sim.plugin import simulated_cell
from runner.backends.sim.sim_backend import SimBackend
from runner.config import ConfigLoader, LoadedTask
from runner.execution.task_run import RunResult, run_task
from runner.planning.plan_request import plan_requests
from runner.planning.task_plan import JobPlan, TaskPlan
from runner.planning.task_planner import plan_task
from runner.registry import SkillRegistry
from skills.rub_calibration import calibrate_on
from skills.torsional_rub import calibrate_torque_on

EXAMPLES = Path(__file__).resolve().parent
TASKS = EXAMPLES / "tasks"


class PlantSample(NamedTuple):
    """The plant's truth at one instant: time [s], object in the fingers (x, y [m], theta [rad]; NaN when
    nothing is held), grasp force [N], and whether the held object still rests on a support."""

    t: float
    x: float
    y: float
    theta: float
    f_n: float
    supported: bool


class PlantProbe:
    """A SimBackend that also samples the plant's truth after every advance; everything else forwards.

    Examples only: the executor never sees the truth, the probe reads it for the metrics.
    """

    def __init__(self, backend: SimBackend) -> None:
        self.backend = backend
        self.samples: list[PlantSample] = []

    def __getattr__(self, name: str):
        return getattr(self.backend, name)

    def advance(self, duration: float) -> None:
        """Simulate `duration` [s] and sample the truth."""
        self.backend.advance(duration)
        obj = self.backend.sim.object
        held = obj is not None and obj.held
        pose = obj.pose() if held else None
        self.samples.append(
            PlantSample(
                self.backend.time(),
                *(pose if held else (np.nan,) * 3),
                self.backend.gripper_state().force,
                bool(held and obj.supported),
            )
        )

    def series(self) -> np.ndarray:
        """Samples as columns t, x, y, theta, f_n, supported. Shape (n, 6)."""
        return np.array(self.samples, dtype=float).reshape(-1, len(PlantSample._fields))


@dataclass
class ExampleRun:
    """One executed example task: the plan, the run, the simulator it ran on, wall clocks [s]."""

    loaded: LoadedTask
    plan: TaskPlan
    result: RunResult
    backend: SimBackend
    planning_wall: float
    execution_wall: float

    def drops(self) -> list[dict]:
        """The plant's drop events, stamped on the backend clock [s]."""
        return self.events("drop")

    def drops_before(self, t: float) -> list[dict]:
        """Drops [backend clock] before t [s]: opening the fingers also loses contact, reported as a drop."""
        return [d for d in self.drops() if d["time"] < t]

    def events(self, kind: str) -> list[dict]:
        """Data of the simulator's events of one kind ("place", "drop", "pick"), oldest first, with time [s]."""
        return [
            {"time": e.time, "cause": e.cause, **e.data}
            for e in self.backend.events()
            if e.kind == kind
        ]


def load(task: Path | str, registry: SkillRegistry | None = None) -> LoadedTask:
    """An example task, validated like `shelfbot validate` does (its root: examples/)."""
    return ConfigLoader(registry or SkillRegistry.default()).load_task(TASKS / task)


def execute(
    loaded: LoadedTask,
    runs: Path,
    plan: TaskPlan | None = None,
    wrap: Callable[[SimBackend], SimBackend] = lambda backend: backend,
    seed: int | None = None,
) -> ExampleRun:
    """Plan (unless given) and run the task on the simulator (noise `seed`, default the planner's);
    `wrap` may put a probe around the backend."""
    started = time.perf_counter()
    requests = plan_requests(loaded.pipeline.requests)
    plan = plan or plan_task(loaded.task, loaded.products, loaded.cell, requests=requests)
    planned = time.perf_counter()
    backends: list[SimBackend] = []

    def factory(task: LoadedTask) -> SimBackend:
        backends.append(wrap(simulated_cell(task, seed)))
        return backends[-1]

    result = run_task(loaded, factory, plan=plan, runs=runs)
    return ExampleRun(
        loaded, plan, result, backends[0], planned - started, time.perf_counter() - planned
    )


def modality_sequences(job: JobPlan) -> dict[str, dict]:
    """Per request R_i of the chosen plan: Algorithm 1's branch, (m_i1, ..., m_iN), segment kinds."""
    if not job.feasible:
        return {}
    return {
        r.name: {
            "branch": r.branch,
            "modalities": list(r.modalities),
            "kinds": [s.kind for s in r.segments],
        }
        for r in job.chosen.requests
    }


def write_metrics(out: Path, metrics: dict) -> Path:
    """DIR/metrics.json, and the same JSON on stdout."""
    out.mkdir(parents=True, exist_ok=True)
    text = strict_json.dumps(metrics, indent=2, default=float)
    (out / "metrics.json").write_text(text + "\n")
    print(text)
    return out / "metrics.json"


def run_selected(
    cases: Sequence,
    run_one: Callable[[object, Path], dict],
    out: Path,
    only: list[str] | None,
    line: Callable[[str, dict], str],
) -> dict:
    """Run the named cases (all when `only` is empty), write DIR/metrics.json, print a line per case."""
    metrics = {c.name: run_one(c, out) for c in cases if not only or c.name in only}
    write_metrics(out, metrics)
    for name, m in metrics.items():
        print(line(name, m))
    return metrics


def command_line(main: Callable, doc: str, names: Sequence[str] = ()) -> None:
    """`--out DIR` (and `--only NAME...` when the example has named cases), then main(out[, only])."""
    parser = argparse.ArgumentParser(description=doc.splitlines()[0])
    parser.add_argument("--out", type=Path, required=True)
    if names:
        parser.add_argument(
            "--only", nargs="*", choices=list(names), help="cases to run; default: all"
        )
    args = parser.parse_args()
    main(args.out, args.only) if names else main(args.out)


class TorqueScale(NamedTuple):
    """The controller's torque scale [-] from the torsional rub (B.2) of `product` on the plant,
    with the translational rub's mu [-] it was read against."""

    scale: float
    mu: float
    product: str

    def report(self) -> dict:
        """For metrics.json: the value and where it came from."""
        return {**self._asdict(), "source": "torsional rub (B.2) on the plant (calibrated)"}


def calibrated_torque_scale(loaded: LoadedTask, product: str) -> tuple[LoadedTask, TorqueScale]:
    """The task with its cell's `tactile.torque_scale` identified by the rubs of appendix B.2 on
    the simulated cell holding `product` (skills.rub_calibration, skills.torsional_rub)."""
    cell, obj = loaded.cell, loaded.products[product]
    mu = calibrate_on(SimBackend.from_cell(cell, seed=0), cell, obj).fit.mu
    scale = calibrate_torque_on(SimBackend.from_cell(cell, seed=0), cell, obj, mu).fit.scale
    tactile = cell.tactile.model_copy(update={"torque_scale": scale})
    cell = cell.model_copy(update={"tactile": tactile})
    return dataclasses.replace(loaded, cell=cell), TorqueScale(scale, mu, product)
