"""Checking parsed YAML against a pydantic model and reporting in the user's own terms."""

from __future__ import annotations

import types
import typing
from typing import Any, TypeVar

from pydantic import BaseModel, ValidationError

from runner.config.exceptions import ConfigError, ConfigIssue
from runner.config.schema_wording import schema_wording
from runner.config.yaml_source import DataPath, YamlSource, format_path

M = TypeVar("M", bound=BaseModel)


def _clean_path(data: Any, loc: tuple) -> DataPath:
    """Drop the union tags pydantic inserts into `loc`, keeping only real keys and indices."""
    path: list[str | int] = []
    for part in loc:
        if _has(data, part):
            data = data[part]
            path.append(part)
        elif isinstance(data, dict) and isinstance(part, str) and not _is_tag(part, data):
            path.append(part)  # a missing key: it is the field in question
            data = None
    return tuple(path)


def _is_tag(part: str, data: dict) -> bool:
    return data.get("type") == part or part.startswith(("function-", "tagged-union"))


def _members(annotation: Any) -> list[Any]:
    origin = typing.get_origin(annotation)
    if origin is typing.Annotated:
        return _members(typing.get_args(annotation)[0])
    if origin in (typing.Union, types.UnionType):
        return [m for a in typing.get_args(annotation) for m in _members(a)]
    return [annotation]


def _model_for(annotation: Any, data: Any) -> Any:
    """The model (or container annotation) a value of `annotation` is checked against."""
    candidates = [m for m in _members(annotation) if m is not type(None)]
    for member in candidates:
        fields = getattr(member, "model_fields", {})
        tag = fields.get("type")
        if tag is not None and isinstance(data, dict) and data.get("type") == tag.default:
            return member
    return candidates[0] if candidates else None


def _step(annotation: Any, part: str | int, data: Any) -> Any:
    model = _model_for(annotation, data)
    if isinstance(model, type) and issubclass(model, BaseModel):
        field = model.model_fields.get(part) if isinstance(part, str) else None
        return field.annotation if field else None
    args = typing.get_args(model)
    if typing.get_origin(model) in (list, tuple) and args:
        return args[0]
    if typing.get_origin(model) is dict and len(args) == 2:
        return args[1]
    return None


def field_names_at(root: type[BaseModel], data: Any, path: DataPath) -> list[str]:
    """Valid keys of the mapping at `path` (empty when it is not a model)."""
    annotation: Any = root
    for part in path:
        annotation = _step(annotation, part, data)
        data = data[part] if isinstance(data, (dict, list)) and _has(data, part) else None
    model = _model_for(annotation, data)
    return (
        list(model.model_fields) if isinstance(model, type) and issubclass(model, BaseModel) else []
    )


def _has(data: Any, part: Any) -> bool:
    return (isinstance(data, dict) and part in data) or (
        isinstance(data, list) and isinstance(part, int) and 0 <= part < len(data)
    )


def issues_from(
    error: ValidationError, src: YamlSource, model: type[BaseModel], prefix: DataPath = ()
) -> list[ConfigIssue]:
    """Translate every pydantic error into a located ConfigIssue."""
    issues = []
    for e in error.errors(include_url=False):
        path = prefix + _clean_path(_at(src.data, prefix), tuple(e["loc"]))
        if e["type"] == "union_tag_invalid":
            path += (e["ctx"]["discriminator"].strip("'"),)
        on_key = e["type"] in ("extra_forbidden",)
        at = path[:-1] if e["type"] == "missing" else path
        key = str(path[-1]) if path else ""
        valid = (
            field_names_at(model, _at(src.data, prefix), path[len(prefix) : -1]) if on_key else []
        )
        said = schema_wording(e, valid, key)
        issue = src.issue(at, said.message, key=on_key, rule=said.rule)
        issues.append(issue._replace(field=format_path(path)))
    return issues


def _at(data: Any, path: DataPath) -> Any:
    for part in path:
        data = data[part]
    return data


def check(model: type[M], src: YamlSource, *, context: dict | None = None) -> M:
    """Validate the whole file against `model`; ConfigError carries every located issue."""
    try:
        return model.model_validate(src.data, context=context)
    except ValidationError as exc:
        raise ConfigError(issues_from(exc, src, model)) from None
