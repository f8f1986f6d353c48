"""Skill plugins: built-ins found by the `@skill` decorator, third parties by entry point.

A skill is a class with a `name`, a one-line `summary` and a pydantic `Params`
model of its stage parameters, so `shelfbot validate` checks a pipeline's
parameters before anything runs. Plugins are checked when they register, not
when they are first used (the stevedore/pluggy discipline). The built-ins are
declared (name, summary, Params, where the class is) and their classes imported
on first use: validating needs none of their planning or simulation code.
"""

from __future__ import annotations

import functools
import importlib
import typing
from dataclasses import dataclass, field
from importlib.metadata import entry_points
from typing import Any, Callable, Iterable, NamedTuple, TypeVar

from pydantic import BaseModel

from runner.exceptions import ShelfbotError

ENTRY_POINT_GROUP = "shelfbot.skills"
_MARK = "__shelfbot_skill__"

T = TypeVar("T", bound=type)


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
        super().__init__(f"unknown {self.what} {name!r}; registered {self.what}s: {', '.join(self.valid)}")


class UnknownSkillError(UnknownNameError):
    """A pipeline names a skill nobody registered."""

    what = "skill"


def skill(name: str) -> Callable[[T], T]:
    """Mark a class as the skill `name`; the registry collects it from its module."""

    def mark(cls: T) -> T:
        setattr(cls, _MARK, name)
        return cls

    return mark


def _type_name(annotation: Any) -> str:
    """'float', or the choices of a Literal: 'R1|R2|R3'."""
    if typing.get_origin(annotation) is typing.Literal:
        return "|".join(str(a) for a in typing.get_args(annotation))
    return getattr(annotation, "__name__", str(annotation))


class SkillDeclaration(NamedTuple):
    """A skill known before its class is imported: its name, the class as 'module:Class', its
    Params model and its one-line summary."""

    name: str
    implementation: str
    params: type[BaseModel]
    summary: str


def _checked_name(name: Any, origin: str) -> str:
    """The skill's name; RegistryError unless it is an identifier."""
    if not isinstance(name, str) or not name.isidentifier():
        raise RegistryError("needs a name that is an identifier (use @skill('name'))",
                            skill=str(name), origin=origin)
    return name


def _check_params(params: Any, name: str, origin: str) -> None:
    """RegistryError unless `params` is a pydantic model class."""
    if not (isinstance(params, type) and issubclass(params, BaseModel)):
        raise RegistryError("needs a `Params` pydantic model of its stage parameters",
                            skill=name, origin=origin)


def _summary(cls: type) -> str:
    """The first line of the class's docstring ('' without one)."""
    return cls.__doc__.strip().splitlines()[0] if cls.__doc__ and cls.__doc__.strip() else ""


def _import_declared(declaration: SkillDeclaration, origin: str) -> type:
    """The class of a declared skill; RegistryError when it cannot be imported (a broken
    environment: a missing planner, simulator...) or its Params is not the declared model."""
    module_name, _, attribute = declaration.implementation.partition(":")
    try:
        cls = getattr(importlib.import_module(module_name), attribute)
    except Exception as exc:  # surfaces where the skill is first used, as a plugin's would at start
        raise RegistryError(f"cannot be imported: {exc}", skill=declaration.name,
                            origin=origin) from exc
    if getattr(cls, "Params", None) is not declaration.params:
        raise RegistryError(f"{declaration.implementation}.Params is not the declared model "
                            f"{declaration.params.__name__}", skill=declaration.name, origin=origin)
    return cls


@dataclass(frozen=True)
class SkillInfo:
    """One registered skill: its parameter model, summary, where it came from, and its class."""

    name: str
    params_model: type[BaseModel]
    summary: str
    origin: str
    load: Callable[[], type] = field(repr=False, compare=False)

    @property
    def cls(self) -> type:
        """The skill's class; a declared one is imported here, the first time it is asked for."""
        return self.load()

    def parameters(self) -> list[tuple[str, str, Any, str]]:
        """Rows (name, type, default, description) of the skill's parameters."""
        rows = []
        for field_name, info in self.params_model.model_fields.items():
            default = "required" if info.is_required() else info.get_default(call_default_factory=True)
            kind = _type_name(info.annotation)
            rows.append((field_name, kind, default, info.description or ""))
        return rows


class SkillRegistry:
    """The skills a pipeline may name, keyed by name."""

    def __init__(self) -> None:
        self._skills: dict[str, SkillInfo] = {}

    @classmethod
    def default(cls) -> "SkillRegistry":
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
        load = functools.cache(functools.partial(_import_declared, declaration, origin))
        return self._add(SkillInfo(name, declaration.params, declaration.summary, origin, load))

    def register_module(self, module: Any) -> None:
        """Register every `@skill`-marked class defined in `module`."""
        for value in vars(module).values():
            if isinstance(value, type) and value.__module__ == module.__name__ and hasattr(value, _MARK):
                self.register(value, origin=f"module {module.__name__}")

    def register_entry_points(self) -> None:
        """Register third-party skills of the entry-point group `shelfbot.skills`."""
        for ep in entry_points(group=ENTRY_POINT_GROUP):
            origin = f"entry point {ep.name} = {ep.value}"
            try:
                loaded = ep.load()
            except Exception as exc:  # a broken plugin must not take the CLI down
                raise RegistryError(f"cannot be imported: {exc}", skill=ep.name, origin=origin) from exc
            self.register(loaded, origin=origin)

    def register(self, cls: type, *, origin: str = "code") -> SkillInfo:
        """Check and add one skill class; raises RegistryError when it is malformed."""
        name = _checked_name(getattr(cls, _MARK, None) or getattr(cls, "name", None), origin)
        params = getattr(cls, "Params", None)
        _check_params(params, name, origin)
        if name in self._skills and self._skills[name].cls is not cls:
            raise RegistryError(f"name already taken by {self._skills[name].origin}", skill=name, origin=origin)
        return self._add(SkillInfo(name, params, _summary(cls), origin, lambda: cls))

    def _add(self, info: SkillInfo) -> SkillInfo:
        self._skills[info.name] = info
        return info

    def get(self, name: str) -> SkillInfo:
        """The skill `name`; UnknownSkillError lists the valid names."""
        if name not in self._skills:
            raise UnknownSkillError(name, self._skills)
        return self._skills[name]

    def names(self) -> list[str]:
        """Registered skill names, sorted."""
        return sorted(self._skills)

    def __contains__(self, name: object) -> bool:
        return name in self._skills
