"""`shelfbot skills` and `shelfbot backends`: what is installed, and where it comes from."""

from __future__ import annotations

import typer

from runner.cli import project
from runner.cli.app import app, interruptible


@app.command()
@interruptible
def skills() -> None:
    """List the registered skills: role (stage, motion_planning, tool), origin, parameters."""
    from runner.cli.parameter_words import parameter_line

    registry = project.registry()
    for name in registry.names():
        info = registry.get(name)
        snapshots = ", snapshots" if info.snapshots else ""
        typer.echo(f"{name}  [{info.role}{snapshots}]  ({info.origin})\n    {info.summary}")
        for param, field in info.params_model.model_fields.items():
            typer.echo(f"    {parameter_line(param, field)}")


@app.command()
@interruptible
def backends() -> None:
    """List the registered backend plugins, where each comes from, and what it is."""
    registry = project.backends()
    for name in registry.names():
        info = registry.get(name)
        typer.echo(f"{name}  ({info.origin})\n    {info.summary}")
