"""`shelfbot calibrate`: a product's mu and beta_A by the translational rub of appendix B."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from runner.cli import project
from runner.cli.app import (
    EXIT_INTERRUPTED,
    EXIT_INVALID,
    EXIT_JOB_FAILED,
    EXIT_OK,
    app,
    fail,
    interruptible,
)
from runner.cli.objects import NameArg
from runner.cli.options import CellOpt, LibraryOpt
from runner.exceptions import ShelfbotError

if TYPE_CHECKING:
    from runner.api.skill import Calibration, ToolSkill
    from runner.config import CellConfig, ObjectConfig

ToolOpt = Annotated[
    str | None,
    typer.Option(
        "--tool",
        metavar="SKILL",
        help="The calibration tool skill (default: the only one, or the built-in).",
    ),
]


@app.command()
@interruptible
def calibrate(
    name: NameArg,
    library: LibraryOpt = Path("objects"),
    cell: CellOpt = Path("cells/action_cube.yaml"),
    yes: Annotated[bool, typer.Option("--yes", help="Write without asking.")] = False,
    seed: int = 0,
    tool: ToolOpt = None,
) -> None:
    """Estimate a product's mu and beta_A by the translational rub of appendix B and update its YAML."""
    the_cell = project.load_cell(cell)
    path, product = project.product(library, name)
    if not yes and not sys.stdin.isatty():  # refused before the rub: nobody could answer after it
        raise fail(
            f"error: refusing to write {project.shown(path)} without a terminal; pass --yes",
            EXIT_INVALID,
        )
    try:
        rub = project.registry().for_role("tool", tool).create()
    except ShelfbotError as exc:
        raise fail(f"error: {exc}", EXIT_INVALID) from None
    try:
        result = _rub(rub, the_cell, product, path, seed)
    except ShelfbotError as exc:
        raise fail(f"error: {exc}", EXIT_JOB_FAILED) from None
    typer.echo(
        f"{name}: mu {product.mu} -> {result.mu:.3f}, beta_A {product.beta_A:.3g} -> "
        f"{result.beta_A:.3g} N s/m^3"
    )
    typer.echo(result.diff() or "(no change)")
    if not result.diff():
        return
    if not yes and not _confirmed(f"write {project.shown(path)}?"):
        raise fail("not written", EXIT_OK)
    result.write()
    typer.echo(f"wrote {project.shown(path)}")


def _rub(
    rub: ToolSkill, cell: CellConfig, product: ObjectConfig, path: Path, seed: int
) -> Calibration:
    """The calibration skill's rub on the cell's backend, connected for it and closed after."""
    backend = project.backends().get(project.backend(cell.backend)).create(cell, seed=seed)
    backend.connect()
    try:
        return rub.calibrate(backend, cell, product, path)
    finally:
        backend.close()


def _confirmed(question: str) -> bool:
    """The user's answer at the terminal; Ctrl-C or Ctrl-D there interrupts, nothing written."""
    try:
        return typer.confirm(question, default=False)
    except typer.Abort:
        raise fail("\ninterrupted: not written", EXIT_INTERRUPTED) from None
