"""`shelfbot validate` and `shelfbot schema`: config files checked, and their JSON Schemas."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from runner.cli import project
from runner.cli.app import EXIT_INVALID, app, fail, interruptible
from runner.cli.options import YAML, MaxBytesOpt, MaxDepthOpt, MaxNodesOpt, RootOpt


@app.command()
@interruptible
def validate(
    paths: Annotated[list[Path], typer.Argument(help="YAML files or folders (every YAML below).")],
    format: Annotated[
        str,
        typer.Option(
            "--format",
            metavar="text|json|github",
            help="text for people; json (versioned) for tools; github: workflow annotations.",
        ),
    ] = "text",
    root: RootOpt = None,
    max_bytes: MaxBytesOpt = YAML.max_bytes,
    max_depth: MaxDepthOpt = YAML.max_depth,
    max_nodes: MaxNodesOpt = YAML.max_nodes,
) -> None:
    """Check config files and everything they reference; exit 2 on any error."""
    from runner.config import ConfigLoader, yaml_files
    from runner.config.issue_report import FORMATS, format_issues
    from runner.config.yaml_limits import YamlLimits

    if format not in FORMATS:
        raise fail(f"unknown --format {format!r}; one of: {', '.join(FORMATS)}", EXIT_INVALID)
    missing = [p for p in paths if not p.exists()]
    if missing:
        raise fail(
            "\n".join(f"{project.shown(p)}: no such file or folder" for p in missing),
            EXIT_INVALID,
        )
    files = yaml_files(paths)
    limits = YamlLimits(max_bytes, max_depth, max_nodes)
    loader = ConfigLoader(project.registry(), root=root, limits=limits)
    for f in files:
        loader.load(f)
    issues = sorted(loader.issues, key=lambda i: (str(i.file), i.line, i.col))
    output = format_issues(issues, format, files)
    if output:
        typer.echo(output, err=bool(issues) and format == "text")
    if issues:
        raise typer.Exit(EXIT_INVALID)


@app.command()
@interruptible
def schema(
    out: Annotated[Path, typer.Option(help="Folder to write <kind>.schema.json into.")] = Path(
        "schemas"
    ),
) -> None:
    """Write JSON Schemas of the four kinds of file (stage parameters per skill), for editors."""
    from runner.config.config_schema import MODELINE, write_schemas
    from runner.exceptions import OutputFolderError

    try:
        written = write_schemas(out, project.registry())
    except OutputFolderError as exc:
        raise fail(f"error: {exc}", EXIT_INVALID) from None
    typer.echo("\n".join(f"wrote {project.shown(target)}" for target in written))
    typer.echo(f"point a file at one with '{MODELINE}<path to {out}>/<kind>.schema.json' atop it")
