"""Skill plugins: built-ins declared in skills/catalog.py, third parties by entry point.

A skill is a class with a `name`, a one-line `summary`, a pydantic `Params` model of its
parameters (so `shelfbot validate` checks a pipeline's parameters before anything runs) and a
role (runner.api.skill: stage, motion_planning or tool). Plugins are checked against their role
when they register, not when they are first used (the stevedore/pluggy discipline). The
built-ins are declared (name, summary, Params, role, where the class is) and their classes
imported and checked on first use: validating needs none of their planning or simulation code.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from dataclasses import dataclass, field
from importlib.metadata import entry_points
from typing import Any

from pydantic import BaseModel

from runner.api.skill import MARK, ROLES, Role, SkillDeclaration, skill
from runner.exceptions import (
    RegistryError,
    RoleNotUniqueError,
    UnknownNameError,
    UnknownSkillError,
    WrongRoleError,
)
from runner.skill_check import (
    check_params,
    check_role,
    checked_name,
    class_summary,
    import_declared,
    mark_of,
    type_name,
)

__all__ = [
    "ENTRY_POINT_GROUP",
    "RegistryError",
    "UnknownNameError",
    "UnknownSkillError",
    "WrongRoleError",
    "RoleNotUniqueError",
    "SkillDeclaration",
    "SkillInfo",
    "SkillRegistry",
    "skill",
]

ENTRY_POINT_GROUP = "shelfbot.skills"


@dataclass(frozen=True)
class SkillInfo:
    """One registered skill: its parameter model, summary, where it came from, its role, whether
    its stage is photographed before and after, and its class."""

    name: str
    params_model: type[BaseModel]
    summary: str
    origin: str
    load: Callable[[], type] = field(repr=False, compare=False)
    role: Role = "stage"
    snapshots: bool = False

    @property
    def cls(self) -> type:
        """The skill's class; a declared one is imported (and checked) here, the first time."""
        return self.load()

    def create(self, params: BaseModel | None = None) -> Any:
        """The skill, constructed with `params` (default: its Params' defaults)."""
        return self.cls(self.params_model() if params is None else params)

    def parameters(self) -> list[tuple[str, str, Any, str]]:
        """Rows (name, type, default, description) of the skill's parameters."""
        rows = []
        for field_name, info in self.params_model.model_fields.items():
            default = (
                "required" if info.is_required() else info.get_default(call_default_factory=True)
            )
            kind = type_name(info.annotation)
            rows.append((field_name, kind, default, info.description or ""))
        return rows


class SkillRegistry:
    """The skills a pipeline, the task planner and the tools may name, keyed by name."""

    def __init__(self) -> None:
        self._skills: dict[str, SkillInfo] = {}

    @classmethod
    def default(cls) -> SkillRegistry:
        """Built-in skills plus every installed `shelfbot.skills` entry point."""
        from skills.catalog import BUILTIN_SKILLS

        registry = cls()
        for declaration in BUILTIN_SKILLS:
            registry.declare(declaration)
        registry.register_entry_points()
        return registry

    def declare(self, declaration: SkillDeclaration) -> SkillInfo:
        """Add a skill whose class is imported on first use; raises RegistryError when malformed."""
        module_name = declaration.implementation.partition(":")[0]
        origin = f"module {module_name}"
        name = checked_name(declaration.name, origin)
        check_params(declaration.params, name, origin)
        if declaration.role not in ROLES:
            raise RegistryError(
                f"declares the role {declaration.role!r}; roles: {', '.join(ROLES)}",
                skill=name,
                origin=origin,
            )
        load = functools.cache(functools.partial(import_declared, declaration, origin))
        return self._add(
            SkillInfo(
                name,
                declaration.params,
                declaration.summary,
                origin,
                load,
                declaration.role,
                declaration.snapshots,
            )
        )

    def register_module(self, module: Any) -> None:
        """Register every `@skill`-marked class defined in `module`."""
        for value in vars(module).values():
            if (
                isinstance(value, type)
                and value.__module__ == module.__name__
                and hasattr(value, MARK)
            ):
                self.register(value, origin=f"module {module.__name__}")

    def register_entry_points(self) -> None:
        """Register third-party skills of the entry-point group `shelfbot.skills`."""
        for ep in entry_points(group=ENTRY_POINT_GROUP):
            origin = f"entry point {ep.name} = {ep.value}"
            try:
                loaded = ep.load()
            except Exception as exc:  # a broken plugin must not take the CLI down
                raise RegistryError(
                    f"cannot be imported: {exc}", skill=ep.name, origin=origin
                ) from exc
            self.register(loaded, origin=origin)

    def register(self, cls: type, *, origin: str = "code") -> SkillInfo:
        """Check and add one skill class; raises RegistryError when it is malformed or does not
        play its declared role."""
        mark = mark_of(cls)
        name = checked_name(mark.name, origin)
        params = getattr(cls, "Params", None)
        check_params(params, name, origin)
        check_role(cls, mark.role, name, origin)
        if name in self._skills and self._skills[name].cls is not cls:
            raise RegistryError(
                f"name already taken by {self._skills[name].origin}", skill=name, origin=origin
            )
        return self._add(
            SkillInfo(
                name, params, class_summary(cls), origin, lambda: cls, mark.role, mark.snapshots
            )
        )

    def _add(self, info: SkillInfo) -> SkillInfo:
        self._skills[info.name] = info
        return info

    def get(self, name: str) -> SkillInfo:
        """The skill `name`; UnknownSkillError lists the valid names."""
        if name not in self._skills:
            raise UnknownSkillError(name, self._skills)
        return self._skills[name]

    def in_role(self, name: str, role: Role) -> SkillInfo:
        """The skill `name`, which must play `role`; WrongRoleError lists those that do."""
        info = self.get(name)
        if info.role != role:
            raise WrongRoleError(name, role, info.role, self.names(role))
        return info

    def for_role(self, role: Role, name: str | None = None) -> SkillInfo:
        """The skill playing `role`: the one named, else the only one, else the only built-in one
        (a plugin competing with a built-in must be named); RoleNotUniqueError when none or several."""
        if name is not None:
            return self.in_role(name, role)
        candidates = self.names(role)
        builtin = [n for n in candidates if self._skills[n].origin.startswith("module skills.")]
        chosen = candidates if len(candidates) == 1 else builtin
        if len(chosen) != 1:
            raise RoleNotUniqueError(role, candidates)
        return self._skills[chosen[0]]

    def names(self, role: Role | None = None) -> list[str]:
        """Registered skill names (of `role` only, when given), sorted."""
        return sorted(n for n, info in self._skills.items() if role is None or info.role == role)

    def __contains__(self, name: object) -> bool:
        return name in self._skills
