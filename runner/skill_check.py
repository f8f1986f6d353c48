"""The checks a skill plugin passes when it registers (the stevedore/pluggy discipline).

A skill needs an identifier for a name, a pydantic `Params` model and a class that subclasses its
role's base (runner.api.skill) with the base's method signatures; a declared built-in is imported
on first use and checked against its declaration. Every failure is a RegistryError naming the
skill, where it came from and where its class is defined.
"""

from __future__ import annotations

import importlib
import inspect
import typing
from typing import Any

from pydantic import BaseModel

from runner.api.skill import MARK, ROLE_BASES, ROLES, SkillDeclaration, SkillMark
from runner.exceptions import RegistryError


def type_name(annotation: Any) -> str:
    """'float', or the choices of a Literal: 'R1|R2|R3'."""
    if typing.get_origin(annotation) is typing.Literal:
        return "|".join(str(a) for a in typing.get_args(annotation))
    return getattr(annotation, "__name__", str(annotation))


def checked_name(name: Any, origin: str) -> str:
    """The skill's name; RegistryError unless it is an identifier."""
    if not isinstance(name, str) or not name.isidentifier():
        raise RegistryError(
            "needs a name that is an identifier (use @skill('name'))",
            skill=str(name),
            origin=origin,
        )
    return name


def check_params(params: Any, name: str, origin: str) -> None:
    """RegistryError unless `params` is a pydantic model class."""
    if not (isinstance(params, type) and issubclass(params, BaseModel)):
        raise RegistryError(
            "needs a `Params` pydantic model of its stage parameters", skill=name, origin=origin
        )


def class_summary(cls: type) -> str:
    """The first line of the class's docstring ('' without one)."""
    return cls.__doc__.strip().splitlines()[0] if cls.__doc__ and cls.__doc__.strip() else ""


def where(cls: Any) -> str:
    """'path/to/module.py:LINE' of a class's definition, its module's name when unknown."""
    try:
        return f"{inspect.getsourcefile(cls)}:{inspect.getsourcelines(cls)[1]}"
    except (OSError, TypeError):
        return getattr(cls, "__module__", repr(cls))


def check_signature(cls: type, base: type, method: str) -> str | None:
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


def check_role(cls: Any, role: Any, name: str, origin: str) -> None:
    """RegistryError unless `cls` subclasses its role's base (runner.api.skill) and implements
    each of its methods with the base's arguments; the message says where the class is."""
    if role not in ROLES:
        raise RegistryError(
            f"declares the role {role!r}; roles: {', '.join(ROLES)}", skill=name, origin=origin
        )
    base = ROLE_BASES[role]
    if not (isinstance(cls, type) and issubclass(cls, base)):
        raise RegistryError(
            f"{where(cls)}: a {role} skill must subclass runner.api.{base.__name__}",
            skill=name,
            origin=origin,
        )
    missing = sorted(getattr(cls, "__abstractmethods__", ()))
    if missing:
        raise RegistryError(
            f"{where(cls)}: a {role} skill needs {', '.join(missing)}()", skill=name, origin=origin
        )
    for method in ("__init__", *sorted(base.__abstractmethods__)):
        problem = check_signature(cls, base, method)
        if problem is not None:
            raise RegistryError(f"{where(cls)}: {problem}", skill=name, origin=origin)


def import_declared(declaration: SkillDeclaration, origin: str) -> type:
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
            f"{where(cls)}: @skill says role {mark.role!r}, snapshots "
            f"{mark.snapshots}; declared {declaration.role!r}, {declaration.snapshots}",
            skill=declaration.name,
            origin=origin,
        )
    check_role(cls, declaration.role, declaration.name, origin)
    return cls


def mark_of(cls: type) -> SkillMark:
    """The class's @skill mark, or one from its `name`, `role` and `snapshots` attributes."""
    mark = getattr(cls, MARK, None)
    if isinstance(mark, SkillMark):
        return mark
    return SkillMark(
        getattr(cls, "name", None),
        getattr(cls, "role", "stage"),
        bool(getattr(cls, "snapshots", False)),
    )
