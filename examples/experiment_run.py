"""What the chapter-4 examples share: load an example task, plan it, run it on the simulator, read the plant.

Only the public pipeline: a task YAML under examples/tasks/ is loaded and validated, planned by
`plan_task` and executed by `run_task` on the embedded simulator. The simulator is kept (`backend`)
so an example can read what the physics did (its "place" and "drop" events, the object in the fingers).
"""

from __future__ import annotations

import json
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

from runner.backends.sim.sim_backend import SimBackend
from runner.config import ConfigLoader, LoadedTask
from runner.execution.simulated_cell import simulated_cell
from runner.execution.task_run import RunResult, run_task
from runner.planning.task_plan import JobPlan, TaskPlan
from runner.planning.task_planner import plan_task
from runner.registry import SkillRegistry

EXAMPLES = Path(__file__).resolve().parent
TASKS = EXAMPLES / "tasks"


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
        """The plant's drop events on the backend clock [s].

        The plant stamps a drop with the held object's own clock, which starts at its pick; an
        object is let go once (dropped or released), so the i-th drop belongs to the i-th pick.
        """
        picks = [e["time"] for e in self.events("pick")]
        return [{**drop, "time": picked + drop["time"]} for picked, drop in zip(picks, self.events("drop"))]

    def events(self, kind: str) -> list[dict]:
        """Data of the simulator's events of one kind ("place", "drop", "pick"), oldest first, with time [s]."""
        return [{"time": e.time, "cause": e.cause, **e.data} for e in self.backend.events() if e.kind == kind]


def load(task: Path | str, registry: SkillRegistry | None = None) -> LoadedTask:
    """An example task, validated like `shelfbot validate` does (its root: examples/)."""
    return ConfigLoader(registry or SkillRegistry.default()).load_task(TASKS / task)


def execute(loaded: LoadedTask, runs: Path, plan: TaskPlan | None = None,
            wrap: Callable[[SimBackend], SimBackend] = lambda backend: backend) -> ExampleRun:
    """Plan (unless given) and run the task on the simulator; `wrap` may put a probe around the backend."""
    started = time.perf_counter()
    plan = plan or plan_task(loaded.task, loaded.products, loaded.cell)
    planned = time.perf_counter()
    backends: list[SimBackend] = []

    def factory(task: LoadedTask) -> SimBackend:
        backends.append(wrap(simulated_cell(task)))
        return backends[-1]

    result = run_task(loaded, factory, plan=plan, runs=runs)
    return ExampleRun(loaded, plan, result, backends[0], planned - started, time.perf_counter() - planned)


def modality_sequences(job: JobPlan) -> dict[str, dict]:
    """Per request R_i of the chosen plan: Algorithm 1's branch, (m_i1, ..., m_iN), segment kinds."""
    if not job.feasible:
        return {}
    return {r.name: {"branch": r.branch, "modalities": list(r.modalities), "kinds": [s.kind for s in r.segments]}
            for r in job.chosen.requests}


def write_metrics(out: Path, metrics: dict) -> Path:
    """DIR/metrics.json, and the same JSON on stdout."""
    out.mkdir(parents=True, exist_ok=True)
    text = json.dumps(metrics, indent=2, default=float)
    (out / "metrics.json").write_text(text + "\n")
    print(text)
    return out / "metrics.json"
