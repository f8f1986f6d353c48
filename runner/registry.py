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
import importlib
import inspect
import typing
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from importlib.metadata import entry_points
from typing import Any

from pydantic import BaseModel

from runner.api.skill import MARK, ROLE_BASES, ROLES, Role, SkillDeclaration, SkillMark, skill
from runner.exceptions import ShelfbotError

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


class RegistryError(ShelfbotError):
    """A plugin (a skill; `what` says which kind) is malformed or clashes with another one."""

    def __init__(self, message: str, *, skill: str, origin: str, what: str = "skill") -> None:
        super().__init__(f"{what} {skill!r} from {origin}: {message}")
        self.skill = skill
        self.origin = origin


class UnknownNameError(ShelfbotError):
    """A name nobody registered (`what`: the kind of plugin); lists the registered ones."""

    what = "plugin"

    def __init__(self, name: str, valid: Iterable[str]) -> None:
        self.name = name
        self.valid = sorted(valid)
        super().__init__(
            f"unknown {self.what} {name!r}; registered {self.what}s: {', '.join(self.valid)}"
        )


class UnknownSkillError(UnknownNameError):
    """A pipeline names a skill nobody registered."""

    what = "skill"


class WrongRoleError(ShelfbotError):
    """A skill asked for in a role it does not play (a pipeline stage that is a tool, say);
    lists the skills that play it."""

    def __init__(self, name: str, role: str, actual: str, valid: Iterable[str]) -> None:
        self.name, self.role, self.actual, self.valid = name, role, actual, sorted(valid)
        super().__init__(
            f"skill {name!r} is a {actual} skill, not a {role} one; {role} skills: "
            f"{', '.join(self.valid) or '(none)'}"
        )


class RoleNotUniqueError(ShelfbotError):
    """No skill, or several, play a role the runner needs one of; lists them."""

    def __init__(self, role: str, valid: Iterable[str]) -> None:
        self.role, self.valid = role, sorted(valid)
        found = ", ".join(self.valid) or "none"
        super().__init__(
            f"{len(self.valid)} {role} skills registered ({found}); need one, or one named"
        )


def _type_name(annotation: Any) -> str:
    """'float', or the choices of a Literal: 'R1|R2|R3'."""
    if typing.get_origin(annotation) is typing.Literal:
        return "|".join(str(a) for a in typing.get_args(annotation))
    return getattr(annotation, "__name__", str(annotation))


def _checked_name(name: Any, origin: str) -> str:
    """The skill's name; RegistryError unless it is an identifier."""
    if not isinstance(name, str) or not name.isidentifier():
        raise RegistryError(
            "needs a name that is an identifier (use @skill('name'))",
            skill=str(name),
            origin=origin,
        )
    return name


def _check_params(params: Any, name: str, origin: str) -> None:
    """RegistryError unless `params` is a pydantic model class."""
    if not (isinstance(params, type) and issubclass(params, BaseModel)):
        raise RegistryError(
            "needs a `Params` pydantic model of its stage parameters", skill=name, origin=origin
        )


def _summary(cls: type) -> str:
    """The first line of the class's docstring ('' without one)."""
    return cls.__doc__.strip().splitlines()[0] if cls.__doc__ and cls.__doc__.strip() else ""


def _where(cls: Any) -> str:
    """'path/to/module.py:LINE' of a class's definition, its module's name when unknown."""
    try:
        return f"{inspect.getsourcefile(cls)}:{inspect.getsourcelines(cls)[1]}"
    except (OSError, TypeError):
        return getattr(cls, "__module__", repr(cls))


def _check_signature(cls: type, base: type, method: str) -> str | None:
    """Why `cls.method` cannot be called as `base.method` is (None when it can)."""
    expected = inspect.signature(getattr(base, method))
    actual = inspect.signature(getattr(cls, method))
    try:
        actual.bind(*[None] * len(expected.parameters))
    except TypeError:
        return (
            f"{cls.__name__}.{method}({', '.join(actual.parameters)}) does not take the "
            f"arguments of {base.__name__}.{method}({', '.join(expected.parameters)})"
        )
    return None


def _check_role(cls: Any, role: Any, name: str, origin: str) -> None:
    """RegistryError unless `cls` subclasses its role's base (runner.api.skill) and implements
    each of its methods with the base's arguments; the message says where the class is."""
    if role not in ROLES:
        raise RegistryError(
            f"declares the role {role!r}; roles: {', '.join(ROLES)}", skill=name, origin=origin
        )
    base = ROLE_BASES[role]
    if not (isinstance(cls, type) and issubclass(cls, base)):
        raise RegistryError(
            f"{_where(cls)}: a {role} skill must subclass runner.api.{base.__name__}",
            skill=name,
            origin=origin,
        )
    missing = sorted(getattr(cls, "__abstractmethods__", ()))
    if missing:
        raise RegistryError(
            f"{_where(cls)}: a {role} skill needs {', '.join(missing)}()", skill=name, origin=origin
        )
    for method in ("__init__", *sorted(base.__abstractmethods__)):
        problem = _check_signature(cls, base, method)
        if problem is not None:
            raise RegistryError(f"{_where(cls)}: {problem}", skill=name, origin=origin)


def _import_declared(declaration: SkillDeclaration, origin: str) -> type:
    """The class of a declared skill; RegistryError when it cannot be imported (a broken
    environment: a missing planner, simulator...), its Params is not the declared model or it
    does not play its declared role."""
    module_name, _, attribute = declaration.implementation.partition(":")
    try:
        cls = getattr(importlib.import_module(module_name), attribute)
    except Exception as exc:  # surfaces where the skill is first used, as a plugin's would at start
        raise RegistryError(
            f"cannot be imported: {exc}", skill=declaration.name, origin=origin
        ) from exc
    if getattr(cls, "Params", None) is not declaration.params:
        raise RegistryError(
            f"{declaration.implementation}.Params is not the declared model "
            f"{declaration.params.__name__}",
            skill=declaration.name,
            origin=origin,
        )
    mark = getattr(cls, MARK, None)
    if mark is not None and (mark.role, mark.snapshots) != (
        declaration.role,
        declaration.snapshots,
    ):
        raise RegistryError(
            f"{_where(cls)}: @skill says role {mark.role!r}, snapshots "
            f"{mark.snapshots}; declared {declaration.role!r}, {declaration.snapshots}",
            skill=declaration.name,
            origin=origin,
        )
    _check_role(cls, declaration.role, declaration.name, origin)
    return cls


def _mark_of(cls: type) -> SkillMark:
    """The class's @skill mark, or one from its `name`, `role` and `snapshots` attributes."""
    mark = getattr(cls, MARK, None)
    if isinstance(mark, SkillMark):
        return mark
    return SkillMark(
        getattr(cls, "name", None),
        getattr(cls, "role", "stage"),
        bool(getattr(cls, "snapshots", False)),
    )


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
            kind = _type_name(info.annotation)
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
        name = _checked_name(declaration.name, origin)
        _check_params(declaration.params, name, origin)
        if declaration.role not in ROLES:
            raise RegistryError(
                f"declares the role {declaration.role!r}; roles: {', '.join(ROLES)}",
                skill=name,
                origin=origin,
            )
        load = functools.cache(functools.partial(_import_declared, declaration, origin))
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
        mark = _mark_of(cls)
        name = _checked_name(mark.name, origin)
        params = getattr(cls, "Params", None)
        _check_params(params, name, origin)
        _check_role(cls, mark.role, name, origin)
        if name in self._skills and self._skills[name].cls is not cls:
            raise RegistryError(
                f"name already taken by {self._skills[name].origin}", skill=name, origin=origin
            )
        return self._add(
            SkillInfo(name, params, _summary(cls), origin, lambda: cls, mark.role, mark.snapshots)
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
