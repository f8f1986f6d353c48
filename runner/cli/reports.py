"""`shelfbot report RUN_DIR`: the figures and summary of an executed run."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from runner.cli import project
from runner.cli.app import EXIT_INVALID, app, fail, interruptible
from runner.exceptions import ShelfbotError


@app.command()
@interruptible
def report(
    run_dir: Annotated[
        Path, typer.Argument(metavar="RUN_DIR", help="A run folder: runs/<timestamp>.")
    ],
) -> None:
    """Draw the figures of an executed run (PNG, like thesis figs. 3.7, 4.6) and summarise it."""
    from runner.execution.run_figures import render

    try:
        figures = render(run_dir)
    except ShelfbotError as exc:
        raise fail(f"error: {exc}", EXIT_INVALID) from None
    typer.echo(figures.summary)
    typer.echo("\n".join(f"figure: {project.shown(f)}" for f in figures.figures))
