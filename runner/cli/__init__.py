"""The `shelfbot` command line: thin typer commands over pure logic; the only place exit codes live.

One module per command group below runner/cli/; each registers its commands on
`runner.cli.app.app` (or a group of it) when imported. A new command or group: a module here and
its name in COMMAND_MODULES.
"""

from __future__ import annotations

from importlib import import_module

from runner.cli.app import EXIT_INTERRUPTED, EXIT_INVALID, EXIT_JOB_FAILED, EXIT_OK, app

# The modules of the commands, in the order `shelfbot --help` lists them.
COMMAND_MODULES = (
    "planning",
    "reports",
    "campaigns",
    "validation",
    "objects",
    "calibration",
    "catalog",
    "ros2",
)
for _module in COMMAND_MODULES:
    import_module(f"runner.cli.{_module}")

__all__ = ["EXIT_INTERRUPTED", "EXIT_INVALID", "EXIT_JOB_FAILED", "EXIT_OK", "app"]
