"""The `shelfbot` console script: signals are held from its first line, then the CLI runs.

Importing the engine takes a noticeable fraction of a second; a SIGTERM or Ctrl-C in that time
must not kill the process silently or print a traceback, so both are held (runner.interruption)
until the command is ready for them: at once for most commands, and for `run` and `plan` once
their run folder exists, so that the report and the recording are always written.
"""

from __future__ import annotations

from runner.interruption import hold, ignore_late


def main() -> None:
    """Console-script entry point."""
    hold()
    from runner.cli import app

    try:
        app(prog_name="shelfbot")  # ends by raising SystemExit with the command's exit code
    finally:
        ignore_late()
