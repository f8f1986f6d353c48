"""Shared helpers of the executor tests: the shipped task cut down to one job, planned once per session."""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path
from typing import NamedTuple

import pytest
from typer.testing import CliRunner

from runner.cli import app
from runner.config import ConfigLoader, LoadedTask
from runner.execution.task_run import RunResult, run_task
from runner.planning.task_plan import TaskPlan
from runner.planning.task_planner import plan_task
from runner.registry import SkillRegistry

ROOT = Path(__file__).resolve().parents[2]
FAST_SKIP = ("visual_servo", "push")  # stages the failure tests do not need


@pytest.fixture(scope="session")
def registry() -> SkillRegistry:
    return SkillRegistry.default()


@pytest.fixture(scope="session")
def shipped(registry) -> LoadedTask:
    return ConfigLoader(registry).load_task(ROOT / "tasks" / "refill.yaml")


def variant(
    loaded: LoadedTask, job: str, skip: tuple[str, ...] = FAST_SKIP, **changes
) -> LoadedTask:
    """One job of the task, without the `skip` skills; changes: task=..., cell=..., products=... models."""
    jobs = [j for j in loaded.task.jobs if j.name == job]
    if (
        "visual_servo" in skip
    ):  # nothing would find the product's real pose: stage it at the rough one
        jobs = [j.model_copy(update={"sim_offset": None}) for j in jobs]
    task = loaded.task.model_copy(update={"jobs": jobs})
    stages = [s for s in loaded.pipeline.stages if s.skill not in skip]
    pipeline = loaded.pipeline.model_copy(update={"stages": stages})
    return dataclasses.replace(loaded, task=changes.pop("task", task), pipeline=pipeline, **changes)


def with_product(loaded: LoadedTask, name: str, **fields) -> LoadedTask:
    """The same task with one product's (controller-side) fields changed."""
    products = dict(loaded.products)
    products[name] = products[name].model_copy(update=fields)
    return dataclasses.replace(loaded, products=products)


def execute(
    loaded: LoadedTask, plan: TaskPlan, runs: Path, registry: SkillRegistry, **kwargs
) -> RunResult:
    """Execute an already planned task on the simulator."""
    return run_task(loaded, plan=plan, runs=runs, registry=registry, **kwargs)


@pytest.fixture(scope="session")
def standing(shipped) -> tuple[LoadedTask, TaskPlan]:
    """P_B to the top left facing: planned with slipping avoidance everywhere."""
    loaded = variant(shipped, "pb_left_top")
    return loaded, plan_task(loaded.task, loaded.products, loaded.cell)


@pytest.fixture(scope="session")
def pivoting(shipped) -> tuple[LoadedTask, TaskPlan]:
    """P_A into the low bottom facing: R4 starts with a gripper pivot (4.4.1)."""
    loaded = variant(shipped, "pa_right_bottom")
    return loaded, plan_task(loaded.task, loaded.products, loaded.cell)


class ShippedRun(NamedTuple):
    """The README's `shelfbot run tasks/refill.yaml`: its exit code, output and run folder."""

    exit_code: int
    output: str
    folder: Path


@pytest.fixture(scope="session")
def shipped_run() -> ShippedRun:
    """The README's command on the shipped task, run once for every test that judges its report."""
    result = CliRunner().invoke(app, ["run", str(ROOT / "tasks" / "refill.yaml")])
    found = re.search(r"^report: (\S+)$", result.output, re.M)
    folder = Path(found.group(1)).parent if found else Path()
    folder = folder if folder.is_absolute() else Path.cwd() / folder
    return ShippedRun(result.exit_code, result.output, folder)
