"""Cross-file checks of a task: products in the library, targets in the cell."""

from __future__ import annotations

from pathlib import Path

from runner.config.cell import CellConfig
from runner.config.exceptions import ConfigIssue
from runner.config.fixture import Shelf
from runner.config.object import ObjectConfig
from runner.config.placement_check import check_placements
from runner.config.task import PlaceTarget, TaskConfig
from runner.config.yaml_source import DataPath, YamlSource

Library = dict[str, tuple[Path, ObjectConfig]]


def _product_issue(
    src: YamlSource, path: DataPath, name: str, library: Library
) -> list[ConfigIssue]:
    if name in library:
        return []
    valid = ", ".join(sorted(library)) or "(the library is empty)"
    message = f"unknown product {name!r}; products: {valid}"
    return [src.issue(path, message, rule="ref.unknown_product")]


def _target_issues(
    src: YamlSource,
    path: DataPath,
    cell: CellConfig,
    fixture: str,
    layer: str | None,
    facing: str | None,
) -> list[ConfigIssue]:
    names = [f.name for f in cell.fixtures]
    if fixture not in names:
        return [
            src.issue(
                path + ("fixture",),
                f"unknown fixture {fixture!r}; fixtures: {', '.join(names)}",
                rule="ref.unknown_fixture",
            )
        ]
    target = cell.fixture(fixture)
    if not isinstance(target, Shelf):
        if layer is not None or facing is not None:
            return [
                src.issue(
                    path + ("layer" if layer else "facing",),
                    f"fixture {fixture!r} is a {target.type}; only shelves have layers and facings",
                    rule="ref.not_a_shelf",
                )
            ]
        return []
    layers = [each.name for each in target.layers]
    if layer not in layers:
        what = "missing layer" if layer is None else f"unknown layer {layer!r}"
        return [
            src.issue(
                path + ("layer",),
                f"{what} of shelf {fixture!r}; layers: {', '.join(layers)}",
                rule="ref.unknown_layer",
            )
        ]
    facings = target.layer(layer).facings
    if facing not in facings:
        what = "missing facing" if facing is None else f"unknown facing {facing!r}"
        return [
            src.issue(
                path + ("facing",),
                f"{what} of layer {layer!r}; facings: {', '.join(facings)}",
                rule="ref.unknown_facing",
            )
        ]
    return []


def _spot_issues(
    src: YamlSource, path: DataPath, cell: CellConfig, target: PlaceTarget
) -> list[ConfigIssue]:
    """`at:` names a spot on a top; a shelf's facing is its spot already."""
    names = [f.name for f in cell.fixtures]
    if target.at is None or target.fixture not in names:
        return []
    if not isinstance(cell.fixture(target.fixture), Shelf):
        return []
    message = f"fixture {target.fixture!r} is a shelf: a facing is its spot, `at:` is for tops"
    return [src.issue(path + ("at",), message, rule="ref.spot_on_shelf")]


def check_task_refs(
    src: YamlSource, task: TaskConfig, cell: CellConfig | None, library: Library
) -> list[ConfigIssue]:
    """Every job's and stock item's product and target must exist, and every placement be free."""
    issues: list[ConfigIssue] = []
    for i, job in enumerate(task.jobs):
        issues += _product_issue(src, ("jobs", i, "product"), job.product, library)
        if cell is not None:
            t = job.place
            issues += _target_issues(src, ("jobs", i, "place"), cell, t.fixture, t.layer, t.facing)
            issues += _spot_issues(src, ("jobs", i, "place"), cell, t)
    for i, item in enumerate(task.stock):
        issues += _product_issue(src, ("stock", i, "product"), item.product, library)
        if cell is not None:
            issues += _target_issues(src, ("stock", i), cell, item.fixture, item.layer, item.facing)
    if issues or cell is None:
        return issues  # placements are only defined once every name resolves
    return check_placements(src, task, cell, {name: model for name, (_, model) in library.items()})
