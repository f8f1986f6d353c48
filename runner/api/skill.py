"""The skill contract: the three roles a skill can play, how one is declared, and a stage's result.

A skill is a class with a `Params` pydantic model, constructed once per run as `cls(params)`,
and one role, declared when it registers (`@skill(name, role=...)` or a catalog declaration):

- `StageSkill` ("stage"): a pipeline stage, `run(ctx: StageContext) -> StageResult`.
- `MotionPlanningSkill` ("motion_planning"): the pivot-aware move (Algorithm 1) the task planner
  calls for R4 and R5: `plan(planner, q0, theta0, T_world_goal) -> PivotResult`.
- `ToolSkill` ("tool"): a command-line tool on a connected backend, such as the friction
  calibration of appendix B: `calibrate(backend, cell, product, product_yaml) -> Calibration`.

The registry refuses a class that is not a subclass of its role's base or whose methods do not
take the base's arguments (`runner.registry.RegistryError`, naming the skill and its source).
"""

from __future__ import annotations

import types
from abc import ABC, abstractmethod
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Literal, NamedTuple, Protocol, TypeVar

import numpy as np
from pydantic import BaseModel

from runner.api.exceptions import StageResultError
from runner.strict_json import Undefined

if TYPE_CHECKING:
    from runner.api.backend import Backend
    from runner.api.stage import StageContext
    from runner.config.cell import CellConfig
    from runner.config.object import ObjectConfig
    from runner.planning.manipulator_planner import ManipulatorPlanner
    from runner.planning.pivot_aware import PivotResult

Role = Literal["stage", "motion_planning", "tool"]
ROLES: tuple[Role, ...] = ("stage", "motion_planning", "tool")
Scalar = bool | int | float | str
# A reading: a number, flag or name; None or Undefined (a number without a value, and why) when
# not taken; or a vector of numbers (a position xyz [m]).
Reading = Scalar | None | Undefined | tuple[float, ...]
# A metric is a reading, or a named group of readings (a placement's).
Metric = Reading | Mapping[str, Reading]
SCALAR_TYPES = (bool, int, float, str)
MARK = "__shelfbot_skill__"

T = TypeVar("T", bound=type)


class SkillMark(NamedTuple):
    """What `@skill` puts on a class: its name, its role, whether the run records camera images
    before and after it (rendering costs ~50 ms a frame, so only stages that want them get them)."""

    name: str
    role: Role
    snapshots: bool


def skill(name: str, *, role: Role = "stage", snapshots: bool = False) -> Callable[[T], T]:
    """Mark a class as the skill `name` playing `role`; the registry collects and checks it."""

    def mark(cls: T) -> T:
        setattr(cls, MARK, SkillMark(name, role, snapshots))
        return cls

    return mark


class SkillDeclaration(NamedTuple):
    """A skill known before its class is imported: its name, the class as 'module:Class', its
    Params model, its one-line summary, its role and whether it wants snapshots (see SkillMark)."""

    name: str
    implementation: str
    params: type[BaseModel]
    summary: str
    role: Role = "stage"
    snapshots: bool = False


@dataclass(frozen=True)
class StageResult:
    """What a stage reports: a one-line message, its metrics (name -> a Reading: bool, int, float,
    str, None or Undefined when not taken, a vector of numbers; or a named group of readings), and
    optionally a corrected estimate of the product's pose T_base_object (4, 4) in the robot base
    frame (the visual servo's), which the executor then uses for the rest of the job."""

    message: str = ""
    metrics: Mapping[str, Metric] = field(default_factory=dict)
    T_base_object: np.ndarray | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "metrics", {k: _plain(v) for k, v in self.metrics.items()})
        bad = {k: v for k, v in self.metrics.items() if not isinstance(k, str) or not _is_metric(v)}
        if bad:
            raise StageResultError(
                "metrics must map names to readings (bool, int, float, str, "
                "None, Undefined, a vector of numbers) or groups of them",
                bad,
            )
        frozen = {
            k: types.MappingProxyType(dict(v)) if isinstance(v, Mapping) else v
            for k, v in self.metrics.items()
        }
        object.__setattr__(self, "metrics", types.MappingProxyType(frozen))
        if self.T_base_object is not None:
            T = np.array(self.T_base_object, dtype=float)
            if T.shape != (4, 4) or not np.all(np.isfinite(T)):
                raise StageResultError("T_base_object must be a finite (4, 4) transform", T.shape)
            T.setflags(write=False)
            object.__setattr__(self, "T_base_object", T)


def _reading(value: object) -> object:
    """numpy scalars as Python ones (np.bool_ is no bool), vectors as tuples of floats."""
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, (list, tuple, np.ndarray)) and all(
        isinstance(v, (int, float, np.number)) and not isinstance(v, bool) for v in value
    ):
        return tuple(float(v) for v in value)
    return value


def _plain(value: object) -> object:
    """_reading of a value, or of each value of a group."""
    if isinstance(value, Mapping):
        return {k: _reading(v) for k, v in value.items()}
    return _reading(value)


def _is_reading(value: object) -> bool:
    return (
        value is None
        or isinstance(value, (*SCALAR_TYPES, Undefined))
        or (isinstance(value, tuple) and all(isinstance(v, float) for v in value))
    )


def _is_metric(value: object) -> bool:
    """A reading, or a mapping of names to readings."""
    if isinstance(value, Mapping):
        return all(isinstance(k, str) and _is_reading(v) for k, v in value.items())
    return _is_reading(value)


class Skill(ABC):
    """What every role shares: the validated `Params` of the skill, kept as `self.params`."""

    Params: type[BaseModel]

    def __init__(self, params: BaseModel) -> None:
        self.params = params


class StageSkill(Skill):
    """A pipeline stage: what it may do and read is the StageContext (runner.api.stage)."""

    @abstractmethod
    def run(self, ctx: StageContext) -> StageResult:
        """Execute the stage with `ctx.params` on the job `ctx` describes; raise a named error
        (runner.api.exceptions) to fail the job."""


class MotionPlanningSkill(Skill):
    """Algorithm 1, PivotingPlan(q0, T_d^b, r_s, r_v, c_t): the task planner's provider for R4, R5.

    Its instance travels to planner worker processes: keep it picklable (a module-level class).
    """

    @abstractmethod
    def plan(
        self, planner: ManipulatorPlanner, q0: np.ndarray, theta0: float, T_world_goal: np.ndarray
    ) -> PivotResult:
        """Segments from arm q0 [rad] and pivot theta0 [rad] to the grasp goal T_world_goal (4, 4)."""


class Calibration(Protocol):
    """What a calibration tool found for a product: μ [-], β_A [N s/m³], and the YAML change."""

    @property
    def mu(self) -> float: ...

    @property
    def beta_A(self) -> float: ...

    def diff(self) -> str:
        """The unified diff of the product's YAML ('' when nothing changes)."""
        ...

    def write(self) -> None:
        """Write the change into the product's YAML."""
        ...


class ToolSkill(Skill):
    """A tool run outside a task on a connected backend (`shelfbot calibrate`)."""

    @abstractmethod
    def calibrate(
        self, backend: Backend, cell: CellConfig, product: ObjectConfig, product_yaml: Path
    ) -> Calibration:
        """Measure `product` (loaded from product_yaml) on `backend`; nothing written yet."""


ROLE_BASES: dict[Role, type[Skill]] = {
    "stage": StageSkill,
    "motion_planning": MotionPlanningSkill,
    "tool": ToolSkill,
}
