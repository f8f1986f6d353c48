"""The options several commands share, with their help and metavars."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from runner.config.yaml_limits import MAX_DEPTH_CEILING, YamlLimits

TaskArg = Annotated[Path, typer.Argument(help="Task YAML, e.g. tasks/refill.yaml.")]
# min=1: fewer than one planning process plans nothing; typer refuses it as a usage error (exit 2).
WorkersOpt = Annotated[int | None, typer.Option(min=1, help="Planning worker processes (>= 1).")]
RootOpt = Annotated[
    Path | None,
    typer.Option(
        help="Project root references must stay inside "
        "(default: nearest folder with cells/ and objects/)."
    ),
]
ViewerOpt = Annotated[bool, typer.Option(help="Stream to a rerun viewer while running.")]
ServeWebOpt = Annotated[
    bool,
    typer.Option(help="Stream to a web viewer on 127.0.0.1 (headless machines); prints its URL."),
]
BackendOpt = Annotated[
    str | None,
    typer.Option(
        "--backend",
        metavar="NAME",
        help="Backend plugin to run on (default: the cell's `backend:`; see `shelfbot backends`).",
    ),
]
OutOpt = Annotated[
    Path | None,
    typer.Option(
        "--out",
        help="Folder receiving the <timestamp>/ run folders (default: <project root>/runs).",
    ),
]

# The YAML reading limits, shared by every command that reads a task or config tree.
YAML = YamlLimits()
MaxBytesOpt = Annotated[
    int, typer.Option("--max-yaml-bytes", min=1, help="Refuse a YAML file of more bytes than this.")
]
MaxDepthOpt = Annotated[
    int,
    typer.Option(
        "--max-yaml-depth",
        min=1,
        max=MAX_DEPTH_CEILING,
        help="Refuse YAML nested more levels deep than this.",
    ),
]
MaxNodesOpt = Annotated[
    int,
    typer.Option(
        "--max-yaml-nodes", min=1, help="Refuse a YAML file of more nodes, aliases expanded."
    ),
]
VariationOpt = Annotated[
    str | None,
    typer.Option(
        metavar="FILE#TRIAL",
        help="Run with the drawn truths of a campaign's trial: DIR/campaign.json#trial-N.",
    ),
]
LibraryOpt = Annotated[Path, typer.Option(help="Folder of product YAML files.")]
CellOpt = Annotated[
    Path, typer.Option(help="Cell YAML whose simulator renders or rubs the product.")
]
