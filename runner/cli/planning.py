"""`shelfbot run` and `shelfbot plan`: plan (and execute) every job of a task."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from runner.cli import project
from runner.cli.app import EXIT_INVALID, EXIT_JOB_FAILED, app, fail, interruptible
from runner.cli.options import (
    YAML,
    BackendOpt,
    MaxBytesOpt,
    MaxDepthOpt,
    MaxNodesOpt,
    OutOpt,
    RootOpt,
    ServeWebOpt,
    TaskArg,
    VariationOpt,
    ViewerOpt,
    WorkersOpt,
)
from runner.exceptions import ShelfbotError
from runner.interruption import exit_code

if TYPE_CHECKING:
    from runner.config import LoadedTask


def _varied(
    loaded: LoadedTask, ref: str | None, backend: str
) -> tuple[LoadedTask, Callable | None]:
    """The task and its backend factory (None: the plugin's), with a campaign trial's variation."""
    from runner.campaign.trial import varied_run
    from runner.campaign.variation_file import load_variation

    if ref is None:
        return loaded, None
    if backend != "sim":  # a variation draws the simulator's truths: no other backend has them
        raise fail(f"error: --variation needs the sim backend, not {backend!r}", EXIT_INVALID)
    try:
        return varied_run(loaded, load_variation(ref))
    except ShelfbotError as exc:
        raise fail(f"error: {exc}", EXIT_INVALID) from None


def _files(report: Path, recording: Path) -> str:
    from runner.live_view import open_command

    return (
        f"report: {project.shown(report)}\nrecording: {project.shown(recording)} "
        f"(open with `{open_command(recording)}`)"
    )


@app.command()
@interruptible
def run(
    task: TaskArg,
    dry_run: Annotated[bool, typer.Option("--dry-run", help="Plan only.")] = False,
    workers: WorkersOpt = None,
    viewer: ViewerOpt = False,
    serve_web: ServeWebOpt = False,
    root: RootOpt = None,
    out: OutOpt = None,
    backend: BackendOpt = None,
    max_bytes: MaxBytesOpt = YAML.max_bytes,
    max_depth: MaxDepthOpt = YAML.max_depth,
    max_nodes: MaxNodesOpt = YAML.max_nodes,
    variation: VariationOpt = None,
) -> None:
    """Plan and execute every job of TASK on its cell's backend (the embedded simulator by default)."""
    from runner.config.yaml_limits import YamlLimits
    from runner.execution.task_run import run_task, summary

    loaded = project.load_task(task, root, YamlLimits(max_bytes, max_depth, max_nodes))
    backend = project.backend(backend or loaded.cell.backend)
    loaded, factory = _varied(loaded, variation, backend)
    runs = project.output(loaded, out)
    live = _live(viewer, serve_web)
    if dry_run:
        _plan(loaded, workers, runs, live)
        return
    try:
        result = run_task(
            loaded,
            factory,
            workers=workers,
            runs=runs,
            registry=project.registry(),
            progress=project.progress,
            backend=backend,
            live=live,
        )
    except ShelfbotError as exc:
        raise fail(f"error: {exc}", EXIT_JOB_FAILED) from None
    typer.echo(summary(result))
    typer.echo(_files(result.report, result.recording))
    if result.interrupted:
        raise fail(
            f"interrupted by {result.signal}: report and recording written",
            exit_code(result.signal),
        )
    if not result.success:
        raise typer.Exit(EXIT_JOB_FAILED)


@app.command()
@interruptible
def plan(
    task: TaskArg,
    workers: WorkersOpt = None,
    root: RootOpt = None,
    out: OutOpt = None,
    max_bytes: MaxBytesOpt = YAML.max_bytes,
    max_depth: MaxDepthOpt = YAML.max_depth,
    max_nodes: MaxNodesOpt = YAML.max_nodes,
    viewer: ViewerOpt = False,
    serve_web: ServeWebOpt = False,
) -> None:
    """Plan every job of TASK without executing it (same as `run --dry-run`)."""
    from runner.config.yaml_limits import YamlLimits

    loaded = project.load_task(task, root, YamlLimits(max_bytes, max_depth, max_nodes))
    runs = project.output(loaded, out)
    _plan(loaded, workers, runs, _live(viewer, serve_web))


def _live(viewer: bool, serve_web: bool):
    """The live view --viewer / --serve-web ask for (None: none), its line on stderr."""
    from runner.live_view import start_live

    live, line = start_live(viewer, serve_web)
    if line:
        typer.echo(line, err=True)
    return live


def _plan(loaded: LoadedTask, workers: int | None, runs: Path, live=None) -> None:
    from runner.dry_run import dry_run, summary

    jobs = len(loaded.task.jobs)
    typer.echo(f"planning {jobs} job(s) of {project.shown(loaded.path)} …", err=True)
    try:
        result = dry_run(loaded, workers=workers, runs=runs, progress=project.progress, live=live)
    except ShelfbotError as exc:
        raise fail(f"error: {exc}", EXIT_JOB_FAILED) from None
    typer.echo(summary(result.plan, loaded.pipeline))
    typer.echo(_files(result.report, result.recording))
    if result.interrupted:
        planned = f"{len(result.plan.jobs)} of {jobs} job(s) planned"
        raise fail(
            f"interrupted by {result.signal} with {planned}: report and recording written",
            exit_code(result.signal),
        )
    if not result.plan.feasible:
        raise typer.Exit(EXIT_JOB_FAILED)
