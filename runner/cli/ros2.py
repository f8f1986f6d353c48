"""`shelfbot ros2 ...`: the ROS 2 command group.

`shelfbot ros2 sim-driver CELL [--task TASK]` serves the embedded simulator as a ROS 2 cell on
the topics of the cell's `ros2:` block, on the loopback only unless `--interface` names another
address, until Ctrl-C or SIGTERM. With a task, its stock stands in its facings and the jobs'
products come into the tray one after the other (runner.backends.ros2.tray_queue) where the
simulator's truth has them; without one the scene holds only the cell's fixtures.

`shelfbot ros2 bag-to-rrd BAG OUT.rrd` converts a run's bag (its `traffic/` folder, the .mcap
or the run folder) to a rerun recording (runner.backends.ros2.bag_conversion).
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Annotated

import typer

from runner.cli import project
from runner.cli.app import EXIT_INVALID, app, fail
from runner.config.yaml_limits import YamlLimits
from runner.exceptions import ShelfbotError
from runner.interruption import arm

ros2_app = typer.Typer(help="ROS 2 cells over DDS (Cyclone DDS, no rclpy).")
app.add_typer(ros2_app, name="ros2")


def _mutes(values: list[str]) -> dict[str, float]:
    """TOPIC=SECONDS pairs; a malformed one is a usage error (exit 2)."""
    out = {}
    for value in values:
        topic, _, seconds = value.partition("=")
        try:
            out[topic] = float(seconds)
        except ValueError:
            raise typer.BadParameter(f"{value!r}: expected TOPIC=SECONDS") from None
    return out


def _serving(cell_path: Path, task: Path | None):
    """The cell and its SimBackend, the task's products staged (exit 2 on a bad YAML)."""
    if task is None:
        cell = project.load_cell(cell_path)
        from runner.backends.sim.plugin import sim_backend

        return cell, sim_backend(cell), None
    return _staged(project.load_task(task, None, YamlLimits()))


def _staged(loaded):
    """The task's cell, its simulator with the stock standing, and the jobs' products queued
    for the tray where the simulator's truth has them (rough pick pose times `sim_offset`)."""
    from runner.backends.ros2.tray_queue import QueuedProduct, TrayQueue
    from runner.backends.sim.plugin import simulated_cell
    from runner.execution.product_stager import sim_offset

    queue = [
        QueuedProduct(job.name, loaded.products[job.product], job.pick.matrix() @ sim_offset(job))
        for job in loaded.task.jobs
    ]
    return loaded.cell, simulated_cell(loaded), TrayQueue(queue)


@ros2_app.command("sim-driver")
def sim_driver(
    cell: Annotated[Path, typer.Argument(help="Cell YAML, e.g. cells/action_cube.yaml.")],
    task: Annotated[Path | None, typer.Option(help="Stage this task's products.")] = None,
    domain_id: Annotated[
        int | None, typer.Option(help="ROS_DOMAIN_ID (default: the cell's).")
    ] = None,
    interface: Annotated[
        str | None, typer.Option(help="DDS interface address (default: the cell's, 127.0.0.1).")
    ] = None,
    camera_rate: Annotated[
        float, typer.Option(min=0.1, help="RGB-D frames per second (rendering is the cost).")
    ] = 15.0,
    wall_clock: Annotated[
        bool, typer.Option(help="Stamp with wall time and publish no /clock.")
    ] = False,
    mute: Annotated[
        list[str] | None, typer.Option(help="TOPIC=SECONDS: silence TOPIC that long after a pick.")
    ] = None,
) -> None:
    """Serve the embedded simulator as a ROS 2 cell (same topics as `backend: ros2`)."""
    loaded_cell, sim, tray = _serving(cell, task)
    try:
        from runner.backends.ros2.plugin import with_domain
        from runner.backends.ros2.sim_driver import SimDriver

        loaded_cell = with_domain(
            loaded_cell, os.environ.get("ROS_DOMAIN_ID") if domain_id is None else domain_id
        )
        if interface is not None:
            ros2 = loaded_cell.ros2.model_copy(update={"interface": interface})
            loaded_cell = loaded_cell.model_copy(update={"ros2": ros2})
        ros2 = loaded_cell.ros2

        driver = SimDriver(sim, loaded_cell, camera_rate, _mutes(mute or []), not wall_clock, tray)
    except ShelfbotError as exc:
        raise fail(f"error: {exc}", EXIT_INVALID) from None
    typer.echo(
        f"sim-driver: serving {loaded_cell.name} on DDS domain {ros2.domain_id} "
        f"via {ros2.interface} (Ctrl-C stops)",
        err=True,
    )
    arm()
    try:
        driver.serve()
    except KeyboardInterrupt:
        typer.echo(f"sim-driver: stopped after {driver.status()}", err=True)


@ros2_app.command("bag-to-rrd")
def bag_to_rrd(
    bag: Annotated[Path, typer.Argument(help="A run's bag: its traffic/ folder, .mcap or run.")],
    out: Annotated[Path, typer.Argument(help="The rerun recording to write (.rrd).")],
) -> None:
    """Convert a ros2 run's bag to a rerun recording (`rerun OUT.rrd` opens it)."""
    from runner.backends.ros2.bag_conversion import bag_to_rrd as convert

    try:
        done = convert(bag, out)
    except ShelfbotError as exc:
        raise fail(f"error: {exc}", EXIT_INVALID) from None
    typer.echo(f"{done.rrd}: {len(done.topics)} topic(s), series added: {', '.join(done.series)}")
