"""`shelfbot campaign`: seeded variations of a task on the simulator, and its success rate."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from runner.cli import project
from runner.cli.app import EXIT_INVALID, EXIT_JOB_FAILED, app, fail, interruptible
from runner.cli.options import YAML, RootOpt, TaskArg
from runner.exceptions import ShelfbotError
from runner.interruption import exit_code

if TYPE_CHECKING:
    from runner.campaign.campaign import CampaignSettings
    from runner.config import LoadedTask

PoseErrorOpt = Annotated[
    tuple[float, float] | None,
    typer.Option(
        metavar="M DEG",
        help=(
            "Each product really stands within ±M m (x, y) and ±DEG degrees (yaw) of its rough "
            "pick pose (default: the jobs' own sim_offset)."
        ),
    ),
]
PickErrorOpt = Annotated[
    tuple[float, float] | None,
    typer.Option(
        metavar="M DEG",
        help=(
            "The rough pick pose itself moves within ±M m and ±DEG degrees: perception's error, "
            "the plan changes with it (default: the jobs' own pick)."
        ),
    ),
]
MuErrorOpt = Annotated[
    float | None,
    typer.Option(
        metavar="FRAC",
        min=0,
        help="True mu, beta_A within ±FRAC of the belief (default: their sim: truth).",
    ),
]
TrialWorkersOpt = Annotated[
    int | None,
    typer.Option(min=1, help="Trials in parallel (default: one per CPU, at most --trials)."),
]
RayOpt = Annotated[
    str | None,
    typer.Option(
        metavar="ADDRESS",
        help="Run the trials on a Ray cluster (HOST:PORT, auto, or local); needs the ray extra.",
    ),
]
RateOpt = Annotated[
    float | None,
    typer.Option(
        min=0, max=1, help="Exit 1 when the campaign's job success rate is below this fraction."
    ),
]
CampaignOutOpt = Annotated[
    Path | None,
    typer.Option(
        "--out",
        help=(
            "Folder of campaign.json and the trials' run folders "
            "(default: <project root>/runs/campaign-<timestamp>)."
        ),
    ),
]


@app.command()
@interruptible
def campaign(
    task: TaskArg,
    trials: Annotated[int, typer.Option(min=1, help="Seeded variations to run.")] = 10,
    seed: Annotated[
        int, typer.Option(min=0, help="Campaign seed (trial i draws from the seeds seed, i).")
    ] = 0,
    pose_error: PoseErrorOpt = None,
    pick_error: PickErrorOpt = None,
    mu_error: MuErrorOpt = None,
    workers: TrialWorkersOpt = None,
    ray: RayOpt = None,
    min_success: RateOpt = None,
    root: RootOpt = None,
    out: CampaignOutOpt = None,
) -> None:
    """Run seeded variations of TASK on the simulator and report the job success rate.

    Each trial draws true poses, friction and sensor noise seeds within the spread asked for.
    Exit 0 when the campaign ran (1 below --min-success or when a worker was lost), 2 bad input,
    130/143 interrupted; OUT/campaign.json holds the trials done in every case.
    """
    from runner.campaign.campaign import run_campaign
    from runner.campaign.campaign_report import all_jobs, summary_table, tally
    from runner.campaign.progress_bar import ProgressBar

    loaded = project.load_task(task, root, YAML)
    settings = _settings(trials, seed, pose_error, pick_error, mu_error, workers, ray)
    folder = project.output(loaded, out or _default_folder(loaded))
    try:
        with ProgressBar(trials) as bar:
            result = run_campaign(loaded, settings, folder, on_trial=bar)
    except ShelfbotError as exc:
        kept = project.shown(folder / "campaign.json")
        raise fail(f"error: {exc} ({kept} keeps the trials done)", EXIT_JOB_FAILED) from None
    typer.echo(summary_table(result))
    typer.echo(f"campaign: {project.shown(result.file)}")
    if result.interrupted:
        raise fail(
            f"interrupted by {result.signal}: campaign.json written with "
            f"{len(result.trials)} trial(s) done",
            exit_code(result.signal),
        )
    rate = tally(all_jobs(result.trials)).rate
    if min_success is not None and not rate >= min_success:
        raise fail(
            f"success rate {rate:.1%} is below --min-success {min_success:.1%}", EXIT_JOB_FAILED
        )


def _settings(*options: object) -> CampaignSettings:
    """The campaign's settings from the options; a spread or a missing Ray is bad input (exit 2)."""
    from runner.campaign.campaign import settings_from_options

    try:
        return settings_from_options(*options)  # typed by the command's options
    except ShelfbotError as exc:
        raise fail(f"error: {exc}", EXIT_INVALID) from None


def _default_folder(loaded: LoadedTask) -> Path:
    from runner.campaign.campaign import default_folder
    from runner.run_folder import RUNS

    return default_folder(loaded.root / RUNS)
