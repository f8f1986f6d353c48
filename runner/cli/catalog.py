"""`shelfbot skills` and `shelfbot backends`: what is installed, and where it comes from."""

from __future__ import annotations

import typer

from runner.cli import project
from runner.cli.app import app, interruptible


@app.command()
@interruptible
def skills() -> None:
    """List the registered skills: role (stage, motion_planning, tool), origin, parameters."""
    registry = project.registry()
    for name in registry.names():
        info = registry.get(name)
        snapshots = ", snapshots" if info.snapshots else ""
        typer.echo(f"{name}  [{info.role}{snapshots}]  ({info.origin})\n    {info.summary}")
        for param, kind, default, text in info.parameters():
            typer.echo(f"    {param}: {kind} = {default!r}  {text}")


@app.command()
@interruptible
def backends() -> None:
    """List the registered backend plugins, where each comes from, and what it is."""
    registry = project.backends()
    for name in registry.names():
        info = registry.get(name)
        typer.echo(f"{name}  ({info.origin})\n    {info.summary}")
