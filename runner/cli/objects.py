"""`shelfbot objects list|show|capture`: the product library."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from runner.cli import project
from runner.cli.app import EXIT_INVALID, fail, interruptible, objects_app
from runner.cli.options import CellOpt, LibraryOpt
from runner.exceptions import ShelfbotError

NameArg = Annotated[str, typer.Argument(metavar="NAME", help="The product's name, e.g. P_A.")]
PoseOpt = Annotated[
    tuple[float, float, float] | None,
    typer.Option(
        metavar="ROLL PITCH YAW",
        help="Roll pitch yaw (radians) of the product lying on the tray, world frame.",
    ),
]


@objects_app.command("list")
@interruptible
def objects_list(library: LibraryOpt = Path("objects")) -> None:
    """List the valid products of the library."""
    found = project.library(library)
    if not found:
        raise fail(f"no valid products in {project.shown(library)}", EXIT_INVALID)
    for name, (path, product) in sorted(found.items()):
        typer.echo(
            f"{name:<16} {len(product.grasps)} grasp(s)  {project.shown(path)}  "
            f"{product.description}"
        )


@objects_app.command("show")
@interruptible
def objects_show(name: NameArg, library: LibraryOpt = Path("objects")) -> None:
    """Show one product as the loader sees it."""
    from runner import strict_json

    path, product = project.product(library, name)
    typer.echo(f"# {project.shown(path)}")
    typer.echo(strict_json.dumps(product.model_dump(mode="json"), indent=2))


@objects_app.command("capture")
@interruptible
def objects_capture(
    name: NameArg,
    library: LibraryOpt = Path("objects"),
    cell: CellOpt = Path("cells/action_cube.yaml"),
    seed: int = 0,
    pose: PoseOpt = None,
    task: Annotated[Path | None, typer.Option(help="Task YAML of --job.")] = None,
    job: Annotated[str | None, typer.Option(help="Capture at this job's pick pose.")] = None,
    grasp: Annotated[list[str] | None, typer.Option(help="Only this grasp (repeatable).")] = None,
) -> None:
    """Render and store a product's pre-grasp reference views (RGB + depth) on the simulator."""
    from runner.backends.sim.capture import capture_product, product_file

    the_cell = project.load_cell(cell)
    if (task is None) != (job is None) or (job is not None and pose is not None):
        raise fail("error: --task and --job go together, and not with --pose", EXIT_INVALID)
    try:
        views = capture_product(
            the_cell,
            product_file(library, name),
            seed=seed,
            T_world_object=_capture_pose(task, job, pose),
            grasps=grasp,
        )
    except ShelfbotError as exc:
        raise fail(f"error: {exc}", EXIT_INVALID) from None
    for view in views:
        typer.echo(f"{name}/{view.grasp}: {_stored(view.image, view.depth, view.written)}")


def _capture_pose(task: Path | None, job: str | None, rpy: tuple[float, float, float] | None):
    """T_world_object of the capture: the job's pick pose, the given roll pitch yaw, or None."""
    from runner.backends.sim.capture import job_pick_pose, pose_from_rpy

    if task is not None and job is not None:
        return job_pick_pose(task, job)
    return pose_from_rpy(rpy) if rpy is not None else None


def _stored(image: Path, depth: Path, written: tuple[Path, ...]) -> str:
    """'wrote A and B', 'A and B unchanged' or 'wrote A; B unchanged' of a captured view's files."""
    wrote = " and ".join(project.shown(p) for p in (image, depth) if p in written)
    kept = " and ".join(project.shown(p) for p in (image, depth) if p not in written)
    return "; ".join(
        ([f"wrote {wrote}"] if wrote else []) + ([f"{kept} unchanged"] if kept else [])
    )
