"""The `shelfbot` command line: thin typer commands over pure logic; the only place exit codes live."""

from __future__ import annotations

import functools
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Annotated

import typer

from runner import strict_json
from runner.api.skill import Calibration, ToolSkill
from runner.backend_registry import BackendRegistry
from runner.config import ConfigError, ConfigLoader, LoadedTask, ObjectConfig, yaml_files
from runner.config.issue_report import FORMATS, display_path, format_issues
from runner.config.loader import KINDS
from runner.config.yaml_limits import MAX_DEPTH_CEILING, YamlLimits
from runner.exceptions import OutputFolderError, ShelfbotError
from runner.interruption import arm, exit_code, signal_name
from runner.registry import SkillRegistry
from runner.run_folder import RUNS, check_output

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


def _fail(message: str, code: int) -> typer.Exit:
    typer.echo(message, err=True)
    return typer.Exit(code)


def _registry() -> SkillRegistry:
    try:
        return SkillRegistry.default()
    except ShelfbotError as exc:
        raise _fail(f"error: {exc}", EXIT_INVALID) from None


def _backends() -> BackendRegistry:
    try:
        return BackendRegistry.default()
    except ShelfbotError as exc:
        raise _fail(f"error: {exc}", EXIT_INVALID) from None


def _backend(name: str) -> str:
    """`name` when a backend plugin has it; exit 2 listing the registered ones otherwise."""
    backends = _backends()
    if name not in backends:
        raise _fail(
            f"error: unknown backend {name!r}; registered backends: {', '.join(backends.names())}",
            EXIT_INVALID,
        )
    return name


def _load_task(task: Path, root: Path | None, limits: YamlLimits) -> LoadedTask:
    try:
        return ConfigLoader(_registry(), root=root, limits=limits).load_task(task)
    except ConfigError as exc:
        raise _fail(format_issues(exc.issues, "text", [task]), EXIT_INVALID) from None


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


def _interruptible(command: Callable) -> Callable:
    """Interrupted, the command exits 128 + the signal's number (not click's "Aborted!", 1).

    `run`, `plan` and `campaign` arm the signals themselves once their folder exists (see main()).
    """
    writes_a_run = command.__name__ in ("run", "plan", "campaign")

    @functools.wraps(command)
    def interruptible(*args, **kwargs):
        try:
            if not writes_a_run:
                arm()
            return command(*args, **kwargs)
        except KeyboardInterrupt as interruption:
            name = signal_name(interruption)
            raise _fail(f"interrupted by {name}", exit_code(name)) from None

    return interruptible


def _output(loaded: LoadedTask, out: Path | None) -> Path:
    """The output folder, checked before any planning (exit 2 when it cannot hold a run)."""
    try:
        return check_output(out or loaded.root / RUNS)
    except OutputFolderError as exc:
        raise _fail(f"error: {exc}", EXIT_INVALID) from None


def _files(report: Path, recording: Path) -> str:
    from runner.live_view import open_command

    return (
        f"report: {display_path(report)}\nrecording: {display_path(recording)} "
        f"(open with `{open_command(recording)}`)"
    )


def _progress(line: str) -> None:
    typer.echo(f"  {line}", err=True)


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
        help="Run with the drawn truths of a campaign's trial: DIR/campaign.json#trial-N."
    ),
]


def _varied(
    loaded: LoadedTask, ref: str | None, backend: str
) -> tuple[LoadedTask, Callable | None]:
    """The task and its backend factory (None: the plugin's), with a campaign trial's variation."""
    from runner.campaign.trial import varied_run
    from runner.campaign.variation_file import load_variation

    if ref is None:
        return loaded, None
    if backend != "sim":  # a variation draws the simulator's truths: no other backend has them
        raise _fail(f"error: --variation needs the sim backend, not {backend!r}", EXIT_INVALID)
    try:
        return varied_run(loaded, load_variation(ref))
    except ShelfbotError as exc:
        raise _fail(f"error: {exc}", EXIT_INVALID) from None


@app.command()
@_interruptible
def run(
    task: TaskArg,
    dry_run: Annotated[bool, typer.Option("--dry-run", help="Plan only.")] = False,
    workers: WorkersOpt = None,
    viewer: ViewerOpt = False,
    serve_web: ServeWebOpt = False,
    root: RootOpt = None,
    out: OutOpt = None,
    backend: BackendOpt = None,
    max_bytes: MaxBytesOpt = YAML.max_bytes,
    max_depth: MaxDepthOpt = YAML.max_depth,
    max_nodes: MaxNodesOpt = YAML.max_nodes,
    variation: VariationOpt = None,
) -> None:
    """Plan and execute every job of TASK on its cell's backend (the embedded simulator by default)."""
    from runner.execution.task_run import run_task, summary

    loaded = _load_task(task, root, YamlLimits(max_bytes, max_depth, max_nodes))
    backend = _backend(backend or loaded.cell.backend)
    loaded, factory = _varied(loaded, variation, backend)
    runs = _output(loaded, out)
    live = _live(viewer, serve_web)
    if dry_run:
        _plan(loaded, workers, runs, live)
        return
    try:
        result = run_task(
            loaded,
            factory,
            workers=workers,
            runs=runs,
            registry=_registry(),
            progress=_progress,
            backend=backend,
            live=live,
        )
    except ShelfbotError as exc:
        raise _fail(f"error: {exc}", EXIT_JOB_FAILED) from None
    typer.echo(summary(result))
    typer.echo(_files(result.report, result.recording))
    if result.interrupted:
        raise _fail(
            f"interrupted by {result.signal}: report and recording written",
            exit_code(result.signal),
        )
    if not result.success:
        raise typer.Exit(EXIT_JOB_FAILED)


@app.command()
@_interruptible
def plan(
    task: TaskArg,
    workers: WorkersOpt = None,
    root: RootOpt = None,
    out: OutOpt = None,
    max_bytes: MaxBytesOpt = YAML.max_bytes,
    max_depth: MaxDepthOpt = YAML.max_depth,
    max_nodes: MaxNodesOpt = YAML.max_nodes,
    viewer: ViewerOpt = False,
    serve_web: ServeWebOpt = False,
) -> None:
    """Plan every job of TASK without executing it (same as `run --dry-run`)."""
    loaded = _load_task(task, root, YamlLimits(max_bytes, max_depth, max_nodes))
    runs = _output(loaded, out)
    _plan(loaded, workers, runs, _live(viewer, serve_web))


def _live(viewer: bool, serve_web: bool):
    """The live view --viewer / --serve-web ask for (None: none), its line on stderr."""
    from runner.live_view import start_live

    live, line = start_live(viewer, serve_web)
    if line:
        typer.echo(line, err=True)
    return live


def _plan(loaded: LoadedTask, workers: int | None, runs: Path, live=None) -> None:
    from runner.dry_run import dry_run, summary

    jobs = len(loaded.task.jobs)
    typer.echo(f"planning {jobs} job(s) of {display_path(loaded.path)} …", err=True)
    try:
        result = dry_run(loaded, workers=workers, runs=runs, progress=_progress, live=live)
    except ShelfbotError as exc:
        raise _fail(f"error: {exc}", EXIT_JOB_FAILED) from None
    typer.echo(summary(result.plan))
    typer.echo(_files(result.report, result.recording))
    if result.interrupted:
        planned = f"{len(result.plan.jobs)} of {jobs} job(s) planned"
        raise _fail(
            f"interrupted by {result.signal} with {planned}: report and recording written",
            exit_code(result.signal),
        )
    if not result.plan.feasible:
        raise typer.Exit(EXIT_JOB_FAILED)


@app.command()
@_interruptible
def report(
    run_dir: Annotated[Path, typer.Argument(help="A run folder: runs/<timestamp>.")],
) -> None:
    """Draw the figures of an executed run (PNG, like thesis figs. 3.7, 4.6) and summarise it."""
    from runner.execution.run_figures import render

    try:
        figures = render(run_dir)
    except ShelfbotError as exc:
        raise _fail(f"error: {exc}", EXIT_INVALID) from None
    typer.echo(figures.summary)
    typer.echo("\n".join(f"figure: {display_path(f)}" for f in figures.figures))


@app.command()
@_interruptible
def validate(
    paths: Annotated[list[Path], typer.Argument(help="YAML files or folders (every YAML below).")],
    format: Annotated[str, typer.Option("--format", help="text, json or github.")] = "text",
    root: RootOpt = None,
    max_bytes: MaxBytesOpt = YAML.max_bytes,
    max_depth: MaxDepthOpt = YAML.max_depth,
    max_nodes: MaxNodesOpt = YAML.max_nodes,
) -> None:
    """Check config files and everything they reference; exit 2 on any error."""
    if format not in FORMATS:
        raise _fail(f"unknown --format {format!r}; one of: {', '.join(FORMATS)}", EXIT_INVALID)
    missing = [p for p in paths if not p.exists()]
    if missing:
        raise _fail(
            "\n".join(f"{display_path(p)}: no such file or folder" for p in missing), EXIT_INVALID
        )
    files = yaml_files(paths)
    loader = ConfigLoader(
        _registry(), root=root, limits=YamlLimits(max_bytes, max_depth, max_nodes)
    )
    for f in files:
        loader.load(f)
    issues = sorted(loader.issues, key=lambda i: (str(i.file), i.line, i.col))
    output = format_issues(issues, format, files)
    if output:
        typer.echo(output, err=bool(issues) and format == "text")
    if issues:
        raise typer.Exit(EXIT_INVALID)


@app.command()
@_interruptible
def schema(
    out: Annotated[Path, typer.Option(help="Folder to write <kind>.schema.json into.")] = Path(
        "schemas"
    ),
) -> None:
    """Write JSON Schemas of the four kinds of file, for editor completion."""
    out.mkdir(parents=True, exist_ok=True)
    for kind, model in KINDS.items():
        target = out / f"{kind}.schema.json"
        target.write_text(
            strict_json.dumps(model.model_json_schema(), indent=2) + "\n", encoding="utf-8"
        )
        typer.echo(f"wrote {display_path(target)}")
    typer.echo(
        f"add '# yaml-language-server: $schema=<path to {out}>/<kind>.schema.json' atop a file"
    )


@app.command()
@_interruptible
def skills() -> None:
    """List the registered skills: role (stage, motion_planning, tool), origin, parameters."""
    registry = _registry()
    for name in registry.names():
        info = registry.get(name)
        snapshots = ", snapshots" if info.snapshots else ""
        typer.echo(f"{name}  [{info.role}{snapshots}]  ({info.origin})\n    {info.summary}")
        for param, kind, default, text in info.parameters():
            typer.echo(f"    {param}: {kind} = {default!r}  {text}")


@app.command()
@_interruptible
def backends() -> None:
    """List the registered backend plugins, where each comes from, and what it is."""
    registry = _backends()
    for name in registry.names():
        info = registry.get(name)
        typer.echo(f"{name}  ({info.origin})\n    {info.summary}")


LibraryOpt = Annotated[Path, typer.Option(help="Folder of product YAML files.")]


def _library(library: Path) -> dict[str, tuple[Path, ObjectConfig]]:
    loader = ConfigLoader(_registry())
    found = {}
    for f in yaml_files([library]) if library.is_dir() else []:
        product = loader.load(f, "object")
        if product is not None:
            found[product.name] = (f, product)
    if loader.issues:
        typer.echo(format_issues(loader.issues, "text", []), err=True)
    return found


@objects_app.command("list")
@_interruptible
def objects_list(library: LibraryOpt = Path("objects")) -> None:
    """List the valid products of the library."""
    found = _library(library)
    if not found:
        raise _fail(f"no valid products in {display_path(library)}", EXIT_INVALID)
    for name, (path, product) in sorted(found.items()):
        typer.echo(
            f"{name:<16} {len(product.grasps)} grasp(s)  {display_path(path)}  {product.description}"
        )


@objects_app.command("show")
@_interruptible
def objects_show(name: str, library: LibraryOpt = Path("objects")) -> None:
    """Show one product as the loader sees it."""
    found = _library(library)
    if name not in found:
        raise _fail(
            f"unknown product {name!r}; products: {', '.join(sorted(found)) or '(none)'}",
            EXIT_INVALID,
        )
    path, product = found[name]
    typer.echo(f"# {display_path(path)}")
    typer.echo(strict_json.dumps(product.model_dump(mode="json"), indent=2))


CellOpt = Annotated[
    Path, typer.Option(help="Cell YAML whose simulator renders or rubs the product.")
]


def _cell(path: Path):
    loader = ConfigLoader(_registry())
    cell = loader.load(path, "cell")
    if cell is None:
        raise _fail(format_issues(loader.issues, "text", [path]), EXIT_INVALID)
    return cell


@objects_app.command("capture")
@_interruptible
def objects_capture(
    name: str,
    library: LibraryOpt = Path("objects"),
    cell: CellOpt = Path("cells/action_cube.yaml"),
    seed: int = 0,
    pose: Annotated[
        tuple[float, float, float] | None,
        typer.Option(
            help="Roll pitch yaw (radians) of the product lying on the tray, world frame."
        ),
    ] = None,
    task: Annotated[Path | None, typer.Option(help="Task YAML of --job.")] = None,
    job: Annotated[str | None, typer.Option(help="Capture at this job's pick pose.")] = None,
    grasp: Annotated[list[str] | None, typer.Option(help="Only this grasp (repeatable).")] = None,
) -> None:
    """Render and store a product's pre-grasp reference views (RGB + depth) on the simulator."""
    from runner.backends.sim.capture import (
        capture_product,
        job_pick_pose,
        pose_from_rpy,
        product_file,
    )

    the_cell = _cell(cell)
    if (task is None) != (job is None) or (job is not None and pose is not None):
        raise _fail("error: --task and --job go together, and not with --pose", EXIT_INVALID)
    try:
        T = (
            job_pick_pose(task, job)
            if job is not None
            else (pose_from_rpy(pose) if pose is not None else None)
        )
        views = capture_product(
            the_cell, product_file(library, name), seed=seed, T_world_object=T, grasps=grasp
        )
    except ShelfbotError as exc:
        raise _fail(f"error: {exc}", EXIT_INVALID) from None
    for view in views:
        typer.echo(f"{name}/{view.grasp}: {_stored(view.image, view.depth, view.written)}")


def _stored(image: Path, depth: Path, written: tuple[Path, ...]) -> str:
    """'wrote A and B', 'A and B unchanged' or 'wrote A; B unchanged' of a captured view's files."""
    wrote = " and ".join(display_path(p) for p in (image, depth) if p in written)
    kept = " and ".join(display_path(p) for p in (image, depth) if p not in written)
    return "; ".join(
        ([f"wrote {wrote}"] if wrote else []) + ([f"{kept} unchanged"] if kept else [])
    )


@app.command()
@_interruptible
def calibrate(
    name: str,
    library: LibraryOpt = Path("objects"),
    cell: CellOpt = Path("cells/action_cube.yaml"),
    yes: Annotated[bool, typer.Option("--yes", help="Write without asking.")] = False,
    seed: int = 0,
    tool: Annotated[
        str | None,
        typer.Option(
            "--tool", help="The calibration tool skill (default: the only one, or the built-in)."
        ),
    ] = None,
) -> None:
    """Estimate a product's mu and beta_A by the translational rub of appendix B and update its YAML."""
    the_cell = _cell(cell)
    found = _library(library)
    if name not in found:
        raise _fail(
            f"unknown product {name!r}; products: {', '.join(sorted(found)) or '(none)'}",
            EXIT_INVALID,
        )
    path, product = found[name]
    if not yes and not sys.stdin.isatty():  # refused before the rub: nobody could answer after it
        raise _fail(
            f"error: refusing to write {display_path(path)} without a terminal; pass --yes",
            EXIT_INVALID,
        )
    try:
        rub = _registry().for_role("tool", tool).create()
    except ShelfbotError as exc:
        raise _fail(f"error: {exc}", EXIT_INVALID) from None
    try:
        result = _rub(rub, the_cell, product, path, seed)
    except ShelfbotError as exc:
        raise _fail(f"error: {exc}", EXIT_JOB_FAILED) from None
    typer.echo(
        f"{name}: mu {product.mu} -> {result.mu:.3f}, beta_A {product.beta_A:.3g} -> "
        f"{result.beta_A:.3g} N s/m^3"
    )
    typer.echo(result.diff() or "(no change)")
    if not result.diff():
        return
    if not yes and not _confirmed(f"write {display_path(path)}?"):
        raise _fail("not written", EXIT_OK)
    result.write()
    typer.echo(f"wrote {display_path(path)}")


def _rub(rub: ToolSkill, cell, product: ObjectConfig, path: Path, seed: int) -> Calibration:
    """The calibration skill's rub on the cell's backend, connected for it and closed after."""
    backend = _backends().get(_backend(cell.backend)).create(cell, seed=seed)
    backend.connect()
    try:
        return rub.calibrate(backend, cell, product, path)
    finally:
        backend.close()


def _confirmed(question: str) -> bool:
    """The user's answer at the terminal; Ctrl-C or Ctrl-D there interrupts, nothing written."""
    try:
        return typer.confirm(question, default=False)
    except typer.Abort:
        raise _fail("\ninterrupted: not written", EXIT_INTERRUPTED) from None


PoseErrorOpt = Annotated[
    tuple[float, float] | None,
    typer.Option(
        metavar="M DEG",
        help=(
            "Each product really stands within ±M m (x, y) and ±DEG degrees (yaw) of its rough pick pose "
            "(default: the jobs' own sim_offset)."
        ),
    ),
]
PickErrorOpt = Annotated[
    tuple[float, float] | None,
    typer.Option(
        metavar="M DEG",
        help=(
            "The rough pick pose itself moves within ±M m and ±DEG degrees: perception's error, the plan "
            "changes with it (default: the jobs' own pick)."
        ),
    ),
]
RateOpt = Annotated[
    float | None,
    typer.Option(
        min=0, max=1, help=("Exit 1 when the campaign's job success rate is below this fraction.")
    ),
]


@app.command()
@_interruptible
def campaign(
    task: TaskArg,
    trials: Annotated[int, typer.Option(min=1, help="Seeded variations to run.")] = 10,
    seed: Annotated[
        int, typer.Option(min=0, help=("Campaign seed (trial i draws from the seeds seed, i)."))
    ] = 0,
    pose_error: PoseErrorOpt = None,
    pick_error: PickErrorOpt = None,
    mu_error: Annotated[
        float | None,
        typer.Option(
            metavar="FRAC",
            min=0,
            help=("True mu, beta_A within ±FRAC of the belief (default: their sim: truth)."),
        ),
    ] = None,
    workers: Annotated[
        int | None,
        typer.Option(min=1, help=("Trials in parallel (default: one per CPU, at most --trials).")),
    ] = None,
    ray: Annotated[
        str | None,
        typer.Option(
            metavar="ADDRESS",
            help=(
                "Run the trials on a Ray cluster (HOST:PORT, auto, or local); needs the ray extra."
            ),
        ),
    ] = None,
    min_success: RateOpt = None,
    root: RootOpt = None,
    out: Annotated[
        Path | None,
        typer.Option(
            "--out",
            help=(
                "Folder of campaign.json and the trials' run folders "
                "(default: <project root>/runs/campaign-<timestamp>)."
            ),
        ),
    ] = None,
) -> None:
    """Run seeded variations of TASK on the simulator and report the job success rate.

    Each trial draws true poses, friction and sensor noise seeds within the spread asked for.
    Exit 0 when the campaign ran (1 below --min-success or when a worker was lost), 2 bad input,
    130/143 interrupted; OUT/campaign.json holds the trials done in every case.
    """
    from runner.campaign.campaign import run_campaign
    from runner.campaign.campaign_report import all_jobs, summary_table, tally
    from runner.campaign.progress_bar import ProgressBar

    loaded = _load_task(task, root, YAML)
    settings = _campaign_settings(trials, seed, pose_error, pick_error, mu_error, workers, ray)
    folder = _output(loaded, out or _campaign_folder(loaded))
    try:
        with ProgressBar(trials) as bar:
            result = run_campaign(loaded, settings, folder, on_trial=bar)
    except ShelfbotError as exc:
        kept = display_path(folder / "campaign.json")
        raise _fail(f"error: {exc} ({kept} keeps the trials done)", EXIT_JOB_FAILED) from None
    typer.echo(summary_table(result))
    typer.echo(f"campaign: {display_path(result.file)}")
    if result.interrupted:
        raise _fail(
            f"interrupted by {result.signal}: campaign.json written with "
            f"{len(result.trials)} trial(s) done",
            exit_code(result.signal),
        )
    rate = tally(all_jobs(result.trials)).rate
    if min_success is not None and not rate >= min_success:
        raise _fail(
            f"success rate {rate:.1%} is below --min-success {min_success:.1%}", EXIT_JOB_FAILED
        )


def _campaign_settings(
    trials: int,
    seed: int,
    pose: tuple[float, float] | None,
    pick: tuple[float, float] | None,
    mu: float | None,
    workers: int | None,
    ray: str | None,
):
    """The campaign's settings from the options; a spread or a missing Ray is bad input (exit 2)."""
    from runner.campaign.campaign import settings_from_options

    try:
        return settings_from_options(trials, seed, pose, pick, mu, workers, ray)
    except ShelfbotError as exc:
        raise _fail(f"error: {exc}", EXIT_INVALID) from None


def _campaign_folder(loaded: LoadedTask) -> Path:
    from runner.campaign.campaign import default_folder

    return default_folder(loaded.root / RUNS)
