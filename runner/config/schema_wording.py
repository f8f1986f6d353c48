"""A pydantic validation error said in the project's words: a short message and a rule code.

pydantic's own wording ("List should have at least 3 items after validation", "Input tag 'table'
found using 'type'") names its internals; a config author wants the field (the caller locates
it), what is allowed, and what was written.
"""

from __future__ import annotations

import difflib
from typing import Any, NamedTuple


class SchemaWording(NamedTuple):
    """What a config issue says, and its stable code (`schema.<what>`)."""

    message: str
    rule: str


# What a value of each pydantic type is called, for "expected …, got …".
_EXPECTED = {
    "float": "a number",
    "int": "an integer",
    "bool": "true or false",
    "string": "text",
    "list": "a list",
    "tuple": "a list",
    "set": "a list",
    "dict": "a mapping",
    "model": "a mapping",
    "model_attributes": "a mapping",
}
_BOUNDS = {
    "greater_than": ">",
    "greater_than_equal": ">=",
    "less_than": "<",
    "less_than_equal": "<=",
}


def shown(value: Any) -> str:
    """A value as the YAML author wrote it, at most 40 characters."""
    if isinstance(value, dict):
        return "a mapping"
    if isinstance(value, list):
        return f"a list of {len(value)}"
    text = (
        {True: "true", False: "false", None: "null"}.get(value, None) if _is_flag(value) else None
    )
    text = text or repr(value)
    return text if len(text) <= 40 else text[:39] + "…"


def _is_flag(value: Any) -> bool:
    return value is None or isinstance(value, bool)


def _choices(expected: str) -> str:
    """pydantic's "'a', 'b' or 'c'" as "a, b, c"."""
    return ", ".join(part.strip().strip("'") for part in expected.replace(" or ", ", ").split(", "))


def _unknown_key(key: str, valid: list[str]) -> str:
    close = difflib.get_close_matches(key, valid, n=1)
    if close:
        return f"unknown key {key!r}; did you mean {close[0]!r}?"
    return f"unknown key {key!r}" + (f"; valid keys: {', '.join(valid)}" if valid else "")


def _expected_type(kind: str) -> str | None:
    """The name of the type a `<type>_type` or `<type>_parsing` error expects, if it is one."""
    for suffix in ("_type", "_parsing"):
        if kind.endswith(suffix) and kind.removesuffix(suffix) in _EXPECTED:
            return _EXPECTED[kind.removesuffix(suffix)]
    return {"int_from_float": "a whole number", "finite_number": "a finite number"}.get(kind)


def _length(kind: str, ctx: dict, got: Any) -> str:
    unit = "characters" if kind.startswith("string") else "values"
    if kind.endswith("too_short"):
        return f"needs at least {ctx['min_length']} {unit}, got {_count(got, ctx)}"
    return f"takes at most {ctx['max_length']} {unit}, got {_count(got, ctx)}"


def _count(got: Any, ctx: dict) -> int:
    return ctx.get("actual_length", len(got) if hasattr(got, "__len__") else 0)


def _tag(kind: str, ctx: dict) -> str:
    name = ctx["discriminator"].strip("'")
    if kind == "union_tag_not_found":
        return f"missing {name!r}: it says which kind of block this is"
    return f"unknown {name} {ctx['tag']!r}; one of: {_choices(ctx['expected_tags'])}"


def schema_wording(error: dict, valid: list[str], key: str) -> SchemaWording:
    """The words and code of one entry of `ValidationError.errors()`.

    `key` is the last part of the error's data path, `valid` the keys allowed beside it.
    """
    kind, ctx, got = error["type"], error.get("ctx") or {}, error.get("input")
    if kind == "extra_forbidden":
        return SchemaWording(_unknown_key(key, valid), "schema.extra_field")
    if kind == "missing":
        return SchemaWording(f"missing required field {key!r}", "schema.missing_field")
    if kind in ("union_tag_invalid", "union_tag_not_found"):
        rule = "schema.unknown_tag" if kind == "union_tag_invalid" else "schema.missing_tag"
        return SchemaWording(_tag(kind, ctx), rule)
    if kind in ("literal_error", "enum"):
        return SchemaWording(
            f"{shown(got)} is not one of: {_choices(ctx['expected'])}", "schema.choice"
        )
    if kind in _BOUNDS:
        bound = next(iter(ctx.values()))
        bound = f"{bound:g}" if isinstance(bound, float) else bound
        return SchemaWording(f"must be {_BOUNDS[kind]} {bound}, got {shown(got)}", "schema.range")
    if kind in ("too_short", "too_long", "string_too_short", "string_too_long"):
        return SchemaWording(_length(kind, ctx, got), "schema.length")
    if kind == "string_pattern_mismatch":
        message = f"{shown(got)} does not match the pattern {ctx['pattern']}"
        return SchemaWording(message, "schema.pattern")
    expected = _expected_type(kind)
    if expected:
        return SchemaWording(f"expected {expected}, got {shown(got)}", "schema.type")
    message = error["msg"].removeprefix("Value error, ").removeprefix("Assertion failed, ")
    if kind.startswith("file_"):  # runner.config.file_ref's own error types
        return SchemaWording(message, "file." + kind.removeprefix("file_"))
    return SchemaWording(message, "schema.value" if kind.endswith("_error") else f"schema.{kind}")
