"""What commands load from the project (registries, tasks, cells, the output folder), or exit 2."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import typer

from runner.cli.app import EXIT_INVALID, fail
from runner.exceptions import ShelfbotError

if TYPE_CHECKING:
    from runner.backend_registry import BackendRegistry
    from runner.config import CellConfig, LoadedTask, ObjectConfig
    from runner.config.yaml_limits import YamlLimits
    from runner.registry import SkillRegistry


def registry() -> SkillRegistry:
    """The installed skills (built-in and plugins)."""
    from runner.registry import SkillRegistry

    try:
        return SkillRegistry.default()
    except ShelfbotError as exc:
        raise fail(f"error: {exc}", EXIT_INVALID) from None


def backends() -> BackendRegistry:
    """The installed backend plugins."""
    from runner.backend_registry import BackendRegistry

    try:
        return BackendRegistry.default()
    except ShelfbotError as exc:
        raise fail(f"error: {exc}", EXIT_INVALID) from None


def backend(name: str) -> str:
    """`name` when a backend plugin has it; exit 2 listing the registered ones otherwise."""
    found = backends()
    if name not in found:
        raise fail(
            f"error: unknown backend {name!r}; registered backends: {', '.join(found.names())}",
            EXIT_INVALID,
        )
    return name


def load_task(task: Path, root: Path | None, limits: YamlLimits) -> LoadedTask:
    """The task and everything it references; exit 2 with located errors."""
    from runner.config import ConfigError, ConfigLoader
    from runner.config.issue_report import format_issues

    try:
        return ConfigLoader(registry(), root=root, limits=limits).load_task(task)
    except ConfigError as exc:
        raise fail(format_issues(exc.issues, "text", [task]), EXIT_INVALID) from None


def load_cell(path: Path) -> CellConfig:
    """One cell file; exit 2 with located errors."""
    from runner.config import ConfigLoader
    from runner.config.issue_report import format_issues

    loader = ConfigLoader(registry())
    cell = loader.load(path, "cell")
    if cell is None:
        raise fail(format_issues(loader.issues, "text", [path]), EXIT_INVALID)
    return cell


def library(folder: Path) -> dict[str, tuple[Path, ObjectConfig]]:
    """The valid products of a library folder by name; the invalid ones reported on stderr."""
    from runner.config import ConfigLoader, yaml_files
    from runner.config.issue_report import format_issues

    loader = ConfigLoader(registry())
    found = {}
    for f in yaml_files([folder]) if folder.is_dir() else []:
        product = loader.load(f, "object")
        if product is not None:
            found[product.name] = (f, product)
    if loader.issues:
        typer.echo(format_issues(loader.issues, "text", []), err=True)
    return found


def product(folder: Path, name: str) -> tuple[Path, ObjectConfig]:
    """The product `name` of a library and its file; exit 2 listing the valid ones."""
    found = library(folder)
    if name not in found:
        raise fail(
            f"unknown product {name!r}; products: {', '.join(sorted(found)) or '(none)'}",
            EXIT_INVALID,
        )
    return found[name]


def output(loaded: LoadedTask, out: Path | None) -> Path:
    """The output folder, checked before any planning (exit 2 when it cannot hold a run)."""
    from runner.exceptions import OutputFolderError
    from runner.run_folder import RUNS, check_output

    try:
        return check_output(out or loaded.root / RUNS)
    except OutputFolderError as exc:
        raise fail(f"error: {exc}", EXIT_INVALID) from None


def shown(path: Path) -> str:
    """`path` as a message shows it: relative to the working directory when below it."""
    from runner.config.issue_report import display_path

    return display_path(path)


def progress(line: str) -> None:
    """A progress line of long work, on stderr."""
    typer.echo(f"  {line}", err=True)
