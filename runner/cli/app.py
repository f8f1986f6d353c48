"""The `shelfbot` typer application: its groups, exit codes, and the one way a command fails.

Commands live in the modules beside this one, one module per command group, and register on
`app` (or a group below it) when runner.cli imports them. Heavy modules are imported inside the
commands, so that `shelfbot --help` stays quick.
"""

from __future__ import annotations

import functools
from collections.abc import Callable

import typer

from runner.interruption import arm, exit_code, signal_name

EXIT_OK, EXIT_JOB_FAILED, EXIT_INVALID = 0, 1, 2  # interrupted: 128 + the signal (130, 143)
EXIT_INTERRUPTED = exit_code("SIGINT")  # Ctrl-C, also at a terminal question

app = typer.Typer(
    help="shelfbot: plan and run shelf-refill tasks with soft-fingertip pivoting grasps.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)
objects_app = typer.Typer(help="The product library.", add_completion=False)
app.add_typer(objects_app, name="objects")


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
