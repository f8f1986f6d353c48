"""Loading config files into validated models, with every cross-file reference checked."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from pydantic import BaseModel, ValidationError

from runner.backend_registry import BackendRegistry
from runner.config.cell import CellConfig
from runner.config.exceptions import ConfigError, ConfigIssue
from runner.config.file_ref import RefContext
from runner.config.grasp_check import product_issues
from runner.config.model_check import check, issues_from
from runner.config.object import ObjectConfig
from runner.config.pipeline import PipelineConfig, Stage
from runner.config.pipeline_check import pipeline_issues
from runner.config.robot_check import UrdfCheck, check_urdf, robot_issues
from runner.config.task import TaskConfig
from runner.config.task_refs import check_task_refs
from runner.config.yaml_limits import YamlLimits
from runner.config.yaml_source import YamlSource, read_yaml
from runner.registry import SkillRegistry, WrongRoleError

KINDS: dict[str, type[BaseModel]] = {
    "object": ObjectConfig,
    "cell": CellConfig,
    "pipeline": PipelineConfig,
    "task": TaskConfig,
}
YAML_SUFFIXES = (".yaml", ".yml")
PROJECT_MARKERS = ("cells", "objects")  # a project: its cells and its product library side by side
ROOT_MARKERS = ("cells", "objects", "tasks")


def find_root(path: Path) -> Path:
    """The project folder of a config file.

    The nearest ancestor holding both cells/ and objects/; failing that, the nearest holding
    any of cells/, objects/, tasks/; failing that, the file's own folder.
    """
    start = path.resolve().parent
    folders = (start, *start.parents)
    for markers, need_all in ((PROJECT_MARKERS, True), (ROOT_MARKERS, False)):
        for folder in folders:
            found = [(folder / m).is_dir() for m in markers]
            if all(found) if need_all else any(found):
                return folder
    return start


def _a(noun: str) -> str:
    """`noun` with its indefinite article: "an object", "a cell"."""
    return f"{'an' if noun[:1] in 'aeiou' else 'a'} {noun}"


def yaml_files(paths: list[Path]) -> list[Path]:
    """The files named, and every YAML file under the folders named, sorted and unique."""
    found: list[Path] = []
    for p in paths:
        found.extend(
            sorted(q for q in p.rglob("*") if q.suffix in YAML_SUFFIXES) if p.is_dir() else [p]
        )
    return list(dict.fromkeys(q.resolve() for q in found))


@dataclass(frozen=True)
class LoadedTask:
    """A task with everything it pulls in, validated."""

    path: Path
    root: Path
    task: TaskConfig
    cell: CellConfig
    pipeline: PipelineConfig
    products: dict[str, ObjectConfig]
    product_files: dict[str, Path]


@dataclass
class ConfigLoader:
    """Loads config files once each and collects every issue it meets."""

    registry: SkillRegistry
    root: Path | None = None
    limits: YamlLimits = field(default_factory=YamlLimits)
    backends: BackendRegistry = field(default_factory=BackendRegistry.default)
    issues: list[ConfigIssue] = field(default_factory=list)
    _loaded: dict[Path, Any] = field(default_factory=dict)
    _sources: dict[Path, YamlSource] = field(default_factory=dict)
    _urdfs: dict[Path, UrdfCheck] = field(default_factory=dict)  # each URDF is loaded once

    def load(self, path: Path, expected: str | None = None, root: Path | None = None) -> Any:
        """The validated model of `path`, or None after recording its issues."""
        path = path.resolve()
        if path not in self._loaded:
            self._loaded[path] = self._load_new(path, root or self.root or find_root(path))
        model = self._loaded[path]
        if model is not None and expected and model.kind != expected:
            self._record(
                [
                    self._sources[path].issue(
                        ("kind",),
                        f"expected {_a(expected)} file, got {_a(model.kind)} file",
                        rule="kind.mismatch",
                    )
                ]
            )
            return None
        return model

    def _record(self, issues: list[ConfigIssue]) -> None:
        self.issues.extend(i for i in issues if i not in self.issues)

    def _load_new(self, path: Path, root: Path) -> Any:
        if not path.is_file():
            self._record([ConfigIssue(path, 1, 1, "", "file not found", "file.not_found")])
            return None
        try:
            src = read_yaml(path, self.limits)
            self._sources[path] = src
            self._record(src.duplicates)
            model = check(self._kind_of(src), src, context={"refs": RefContext(path.parent, root)})
            self._check_semantics(src, model, root)
            return None if src.duplicates else model
        except ConfigError as exc:
            self._record(exc.issues)
            return None

    def _kind_of(self, src: YamlSource) -> type[BaseModel]:
        kind = src.data.get("kind") if isinstance(src.data, dict) else None
        if kind not in KINDS:
            what = "missing 'kind'" if kind is None else f"unknown kind {kind!r}"
            rule = "kind.missing" if kind is None else "kind.unknown"
            message = f"{what}; one of: {', '.join(KINDS)}"
            raise ConfigError([src.issue(("kind",), message, key=True, rule=rule)])
        return KINDS[kind]

    def _check_semantics(self, src: YamlSource, model: Any, root: Path) -> None:
        if model.kind == "cell":
            self._check_cell(src, model)
        elif model.kind == "pipeline":
            self._check_pipeline(src, model)
        elif model.kind == "task":
            self._check_task(src, model, root)

    def _check_cell(self, src: YamlSource, cell: CellConfig) -> None:
        urdf = cell.robot.urdf
        if urdf not in self._urdfs:
            self._urdfs[urdf] = check_urdf(urdf)
        issues = robot_issues(src, cell, self._urdfs[urdf])
        if cell.backend not in self.backends:
            valid = ", ".join(self.backends.names())
            issues.append(
                src.issue(
                    ("backend",),
                    f"unknown backend {cell.backend!r}; registered: {valid}",
                    rule="ref.unknown_backend",
                )
            )
        if issues:
            raise ConfigError(issues)

    def _check_pipeline(self, src: YamlSource, pipeline: PipelineConfig) -> None:
        located = pipeline.located_stages()
        issues = [i for at, s in located for i in self._stage_issues(src, at, s)]
        issues += pipeline_issues(src, pipeline)
        if issues:
            raise ConfigError(issues)

    def _stage_issues(self, src: YamlSource, at: tuple, stage: Stage) -> list[ConfigIssue]:
        """Why the stage at data path `at` cannot run: its skill unknown or not a stage skill,
        its params wrong."""
        if stage.skill not in self.registry:
            valid = ", ".join(self.registry.names())
            message = f"unknown skill {stage.skill!r}; registered: {valid}"
            return [src.issue((*at, "skill"), message, rule="ref.unknown_skill")]
        try:
            params_model = self.registry.in_role(stage.skill, "stage").params_model
        except WrongRoleError as exc:  # a planner or a tool is not a stage
            return [src.issue((*at, "skill"), str(exc), rule="ref.wrong_role")]
        try:
            params_model.model_validate(stage.params)
        except ValidationError as exc:
            return issues_from(exc, src, params_model, prefix=(*at, "params"))
        return []

    def _check_task(self, src: YamlSource, task: TaskConfig, root: Path) -> None:
        cell = self.load(task.cell, "cell", root)
        if cell is None:
            invalid = "the cell file is invalid (see its errors)"
            self._record([src.issue(("cell",), invalid, rule="ref.invalid_file")])
        pipeline = self.load(task.pipeline, "pipeline", root)
        if pipeline is None:
            self._record(
                [
                    src.issue(
                        ("pipeline",),
                        "the pipeline file is invalid (see its errors)",
                        rule="ref.invalid_file",
                    )
                ]
            )
        products = self.library(src, task, root)
        issues = check_task_refs(src, task, cell, products)
        if cell is not None:
            issues += self._check_products(src, task, cell, pipeline, products)
        if issues:
            raise ConfigError(issues)

    def _check_products(
        self,
        src: YamlSource,
        task: TaskConfig,
        cell: CellConfig,
        pipeline: PipelineConfig | None,
        products: dict[str, tuple[Path, ObjectConfig]],
    ) -> list[ConfigIssue]:
        """Record in each product file why the cell cannot pick it; name those products at the jobs."""
        k_s = self.safety_gain(pipeline)
        unpickable: set[str] = set()
        for name, (path, product) in products.items():
            found = product_issues(self._sources[path], product, cell, k_s)
            self._record(found)
            if found:
                unpickable.add(name)
        return [
            src.issue(
                ("jobs", i, "product"),
                f"product {job.product!r} cannot be picked with cell "
                f"{cell.name!r} (see its errors)",
                rule="grasp.unpickable",
            )
            for i, job in enumerate(task.jobs)
            if job.product in unpickable
        ]

    def safety_gain(self, pipeline: PipelineConfig | None) -> float:
        """The largest k_s a stage of `pipeline` sets or defaults to; 1 (the bare weight) when none has."""
        gains = [1.0]
        for _, stage in pipeline.located_stages() if pipeline else []:
            model = self.registry.get(stage.skill).params_model
            if "k_s" in model.model_fields:
                gains.append(model.model_validate(stage.params).k_s)
        return max(gains)

    def library(
        self, src: YamlSource, task: TaskConfig, root: Path
    ) -> dict[str, tuple[Path, ObjectConfig]]:
        """Product name -> (file, model) of every product the task's library lists."""
        found: dict[str, tuple[Path, ObjectConfig]] = {}
        for i, entry in enumerate(task.products):
            files = yaml_files([entry]) if entry.exists() else []
            if not files:
                none = f"no product files at {entry}"
                self._record([src.issue(("products", i), none, rule="ref.no_products")])
            for f in files:
                self._add_product(f, root, found)
        return found

    def _add_product(
        self, path: Path, root: Path, found: dict[str, tuple[Path, ObjectConfig]]
    ) -> None:
        product = self.load(path, "object", root)
        if product is None:
            return
        if product.name in found and found[product.name][0] != path.resolve():
            other = found[product.name][0]
            self._record(
                [
                    self._sources[path.resolve()].issue(
                        ("name",),
                        f"duplicate product name {product.name!r} (also in {other})",
                        rule="ref.duplicate_product",
                    )
                ]
            )
            return
        found[product.name] = (path.resolve(), product)

    def load_task(self, path: Path) -> LoadedTask:
        """Load a task and everything it references; ConfigError lists every issue of every file."""
        task = self.load(path, "task")
        if task is None or self.issues:
            raise ConfigError(self.issues)
        root = self.root or find_root(path)
        library = self.library(self._sources[path.resolve()], task, root)
        return LoadedTask(
            path.resolve(),
            root,
            task,
            self._loaded[task.cell],
            self._loaded[task.pipeline],
            {n: m for n, (_, m) in library.items()},
            {n: f for n, (f, _) in library.items()},
        )
