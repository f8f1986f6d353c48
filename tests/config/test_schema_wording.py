"""pydantic's errors in the project's words: the field's allowed values, what was written."""

from __future__ import annotations

from typing import Annotated, Literal

import pytest
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from runner.config.schema_wording import SchemaWording, schema_wording


class _Tray(BaseModel):
    type: Literal["tray"]


class _Desk(BaseModel):
    type: Literal["desk"]


class _Block(BaseModel):
    model_config = ConfigDict(extra="forbid")
    rpy: list[float] = Field(default=[0, 0, 0], min_length=3, max_length=3)
    mu: float = Field(default=0.5, gt=0)
    passes: int = Field(default=1, ge=1, le=5)
    request: Literal["R1", "R2"] = "R1"
    name: str = Field(default="a", pattern=r"^[a-z]+$")
    fixture: Annotated[_Tray | _Desk, Field(discriminator="type")] = _Tray(type="tray")
    flag: bool = False


def _said(data: dict) -> SchemaWording:
    with pytest.raises(ValidationError) as caught:
        _Block.model_validate(data)
    (error,) = caught.value.errors(include_url=False)
    key = str(error["loc"][-1]) if error["loc"] else ""
    return schema_wording(error, list(_Block.model_fields), key)


@pytest.mark.parametrize(
    "data, message, rule",
    [
        ({"rpy": [0, 0]}, "needs at least 3 values, got 2", "schema.length"),
        ({"rpy": [0, 0, 0, 1]}, "takes at most 3 values, got 4", "schema.length"),
        ({"mu": -0.2}, "must be > 0, got -0.2", "schema.range"),
        ({"passes": 9}, "must be <= 5, got 9", "schema.range"),
        ({"request": "R9"}, "'R9' is not one of: R1, R2", "schema.choice"),
        (
            {"fixture": {"type": "table"}},
            "unknown type 'table'; one of: tray, desk",
            "schema.unknown_tag",
        ),
        (
            {"fixture": {}},
            "missing 'type': it says which kind of block this is",
            "schema.missing_tag",
        ),
        ({"mu": "high"}, "expected a number, got 'high'", "schema.type"),
        ({"passes": 1.5}, "expected a whole number, got 1.5", "schema.type"),
        ({"flag": "maybe"}, "expected true or false, got 'maybe'", "schema.type"),
        ({"rpy": {"a": 1}}, "expected a list, got a mapping", "schema.type"),
        ({"name": "A,B"}, "'A,B' does not match the pattern ^[a-z]+$", "schema.pattern"),
        ({"mux": 1}, "unknown key 'mux'; did you mean 'mu'?", "schema.extra_field"),
    ],
)
def test_each_error_is_said_in_the_projects_words(data, message, rule):
    assert _said(data) == SchemaWording(message, rule)


def test_no_wording_of_pydantic_leaks_into_a_message():
    for data in ({"rpy": [0]}, {"fixture": {"type": "x"}}, {"mu": "x"}, {"request": 3}):
        message = _said(data).message
        assert "Input" not in message and "after validation" not in message
