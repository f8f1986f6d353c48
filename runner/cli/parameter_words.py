"""A skill parameter as `shelfbot skills` words it: "k_s (number; default 1.1): …".

Python's spelling of a type (`Optional`, `R4|R5`, `list`) is not the YAML author's; this says
what may be written there and what holds when nothing is.
"""

from __future__ import annotations

import types
import typing
from pathlib import Path
from typing import Any

from pydantic import BaseModel
from pydantic.fields import FieldInfo

_NAMES: dict[Any, tuple[str, str]] = {  # a type: (one, several)
    float: ("number", "numbers"),
    int: ("integer", "integers"),
    bool: ("true or false", "true/false values"),
    str: ("text", "texts"),
    Path: ("path", "paths"),
    dict: ("mapping", "mappings"),
}


def _members(annotation: Any) -> list[Any]:
    """The alternatives of a union (Optional included), or the annotation itself."""
    if typing.get_origin(annotation) is typing.Annotated:
        return _members(typing.get_args(annotation)[0])
    if typing.get_origin(annotation) in (typing.Union, types.UnionType):
        return [m for a in typing.get_args(annotation) for m in _members(a)]
    return [annotation]


def _one(annotation: Any, plural: bool = False) -> str:
    """The words for a value of `annotation` (not a union)."""
    origin, args = typing.get_origin(annotation), typing.get_args(annotation)
    if origin is typing.Annotated:
        return _one(args[0], plural)
    if origin is typing.Literal:
        return "one of " + ", ".join(_written(a) for a in args)
    if origin in (list, tuple, set) or annotation in (list, tuple, set):
        inner = [a for a in args if a is not Ellipsis]
        return f"list of {_one(inner[0], plural=True)}" if inner else "list"
    if origin is dict:
        return "mapping"
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return f"mapping ({annotation.__name__})"
    one, several = _NAMES.get(annotation, (getattr(annotation, "__name__", str(annotation)),) * 2)
    return several if plural else one


def type_words(annotation: Any) -> str:
    """What may be written for a parameter of `annotation`: "number", "one of R4, R5"…"""
    kinds = [m for m in _members(annotation) if m is not type(None)]
    return " or ".join(dict.fromkeys(_one(m) for m in kinds)) or "null"


def _written(value: Any) -> str:
    """`value` as it would be written in YAML."""
    if isinstance(value, bool) or value is None:
        return {True: "true", False: "false", None: "null"}[value]
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_written(v) for v in value) + "]"
    return str(value)


def default_words(info: FieldInfo) -> str:
    """ "required", "optional" (no default value) or "default <value>"."""
    if info.is_required():
        return "required"
    default = info.get_default(call_default_factory=True)
    return "optional" if default is None else f"default {_written(default)}"


def parameter_line(name: str, info: FieldInfo) -> str:
    """One parameter: `name (type; default): description`."""
    text = f": {info.description}" if info.description else ""
    return f"{name} ({type_words(info.annotation)}; {default_words(info)}){text}"
