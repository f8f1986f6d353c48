"""The `shelfbot` typer application: its groups, exit codes, and the one way a command fails.

Commands live in the modules beside this one, one module per command group, and register on
`app` (or a group below it) when runner.cli imports them. Heavy modules are imported inside the
commands, so that `shelfbot --help` stays quick.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from typing import Annotated

import typer

from runner.cli.readable_help import ReadableGroup
from runner.interruption import arm, exit_code, signal_name

EXIT_OK, EXIT_JOB_FAILED, EXIT_INVALID = 0, 1, 2  # interrupted: 128 + the signal (130, 143)
EXIT_INTERRUPTED = exit_code("SIGINT")  # Ctrl-C, also at a terminal question

app = typer.Typer(
    cls=ReadableGroup,
    help="shelfbot: plan and run shelf-refill tasks with soft-fingertip pivoting grasps.",
    no_args_is_help=True,
    pretty_exceptions_enable=False,
)
objects_app = typer.Typer(help="The product library.", add_completion=False)
app.add_typer(objects_app, name="objects")


def installed_version() -> str:
    """shelfbot's version from its package metadata."""
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("shelfbot")
    except PackageNotFoundError:
        return "(not installed: run `make install` or `pip install -e .`)"


def _print_version(asked: bool) -> None:
    if asked:
        typer.echo(f"shelfbot {installed_version()}")
        raise typer.Exit()


@app.callback()
def shelfbot(
    show_version: Annotated[
        bool,
        typer.Option(
            "--version", callback=_print_version, is_eager=True, help="Print the version and exit."
        ),
    ] = False,
) -> None:
    """shelfbot: plan and run shelf-refill tasks with soft-fingertip pivoting grasps."""


def fail(message: str, code: int) -> typer.Exit:
    """The exit to raise: `message` on stderr, then exit `code`."""
    typer.echo(message, err=True)
    return typer.Exit(code)


def interruptible(command: Callable) -> Callable:
    """Interrupted, the command exits 128 + the signal's number (not click's "Aborted!", 1).

    `run`, `plan` and `campaign` arm the signals themselves once their folder exists
    (see runner.entry_point).
    """
    writes_a_run = command.__name__ in ("run", "plan", "campaign")

    @functools.wraps(command)
    def interruptible_command(*args, **kwargs):
        try:
            if not writes_a_run:
                arm()
            return command(*args, **kwargs)
        except KeyboardInterrupt as interruption:
            name = signal_name(interruption)
            raise fail(f"interrupted by {name}", exit_code(name)) from None

    return interruptible_command
