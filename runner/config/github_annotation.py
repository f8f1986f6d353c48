"""GitHub Actions workflow commands: `::error file=…,line=…::message`, escaped per the spec.

The runner's toolkit (actions/toolkit, packages/core/src/command.ts) escapes a command's data
(`%`, CR, LF) and, more strictly, its property values (also `:` and `,`), so that a file called
`objects/a,b:c.yaml` or a message holding `%` survive the round trip.
"""

from __future__ import annotations

_DATA = (("%", "%25"), ("\r", "%0D"), ("\n", "%0A"))
_PROPERTY = (*_DATA, (":", "%3A"), (",", "%2C"))


def _escaped(text: str, table: tuple[tuple[str, str], ...]) -> str:
    for raw, code in table:  # "%" first: the codes themselves hold one
        text = text.replace(raw, code)
    return text


def escape_data(text: str) -> str:
    """A command's message: %, CR and LF escaped."""
    return _escaped(text, _DATA)


def escape_property(text: str) -> str:
    """A property value: %, CR, LF, `:` and `,` escaped."""
    return _escaped(text, _PROPERTY)


def workflow_command(command: str, properties: dict[str, str | int], message: str) -> str:
    """`::command key=value,…::message` with every value and the message escaped."""
    props = ",".join(f"{key}={escape_property(str(value))}" for key, value in properties.items())
    return f"::{command}{' ' if props else ''}{props}::{escape_data(message)}"
