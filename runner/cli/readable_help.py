"""Help and usage errors in the words of a command line, not of Python's: `TASK`, `PATH`.

The installed typer labels values by their annotation (`<path>`, `<bool>` even for a flag) and
writes a required argument `{task}` in the usage line. ReadableGroup, the class of the root
group, relabels every command's parameters once they are built: an argument by its upper-case
name, an option by the kind of value it takes (nothing for a flag), unless it names its own
metavar.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterator
from typing import Any

from typer.core import TyperArgument, TyperGroup

try:  # the click typer is built on: its own copy since it vendored click, else click itself
    from typer import _click as click
except ImportError:  # pragma: no cover (an older typer)
    import click  # type: ignore[no-redef]

# typer's labels of a value's type and what help says instead.
_LABELS = {"int": "INTEGER", "float": "NUMBER", "str": "TEXT", "path": "PATH", "bool": ""}


def readable_type(label: str | None) -> str | None:
    """typer's `<int>`, `<list[str]>`, `<float,float>`, `<int range>` as INTEGER, TEXT..., …"""
    if label is None:
        return None
    bare = label.removeprefix("<").removesuffix(">").removesuffix(" range")
    many = re.fullmatch(r"list\[(.*)\]", bare)
    if many:
        return f"{readable_type(many.group(1))}..."
    if "," in bare:
        return " ".join(_LABELS.get(part, part.upper()) for part in bare.split(","))
    return _LABELS.get(bare, bare.upper())


def _relabelled(display: Callable[[click.Context], str | None]) -> Callable:
    def display_type_rich(ctx: click.Context) -> str | None:
        return readable_type(display(ctx))

    return display_type_rich


def _argument(param: TyperArgument) -> None:
    """`TASK` in the usage line (`[TASK]` when optional, `PATH...` when repeated)."""
    name = param.metavar or (param.name or "").upper()
    param.metavar = name
    usage = (name if param.required else f"[{name}]") + ("..." if param.nargs != 1 else "")

    def get_usage_pieces(ctx: click.Context) -> list[str]:
        return [usage]

    def display_type_rich(ctx: click.Context) -> None:
        return None  # the name says it: TASK, PATHS

    param.get_usage_pieces = get_usage_pieces  # type: ignore[method-assign]
    param.display_type_rich = display_type_rich  # type: ignore[method-assign]


def _option(param: click.Parameter) -> None:
    if param.metavar is None and hasattr(param, "display_type_rich"):
        param.display_type_rich = _relabelled(param.display_type_rich)  # type: ignore[attr-defined]


def _help_option(command: click.Command) -> None:
    """The help option is built on first use: relabel it then."""
    build = command.get_help_option

    def get_help_option(ctx: click.Context) -> click.Option | None:
        option = build(ctx)
        if option is not None and option.metavar is None:
            option.metavar = ""  # a flag takes no value
        return option

    command.get_help_option = get_help_option  # type: ignore[method-assign]


def _commands(command: click.Command) -> Iterator[click.Command]:
    yield command
    for sub in getattr(command, "commands", {}).values():
        yield from _commands(sub)


def _relabel_params(command: click.Command) -> None:
    for param in command.params:
        if not getattr(param, "_relabelled", False):
            _argument(param) if isinstance(param, TyperArgument) else _option(param)
            param._relabelled = True  # type: ignore[attr-defined]


def relabel(root: click.Command) -> None:
    """Relabel every parameter of `root` and of the commands below it."""
    for command in _commands(root):
        _help_option(command)
        _relabel_params(command)


class ReadableGroup(TyperGroup):
    """The root group: its commands' help relabelled once they are all built, its own options
    (typer adds the completion ones after building it) when its help is shown; a refused option
    value said in the project's words."""

    def __init__(self, **attrs: Any) -> None:
        super().__init__(**attrs)
        relabel(self)

    def format_help(self, ctx: click.Context, formatter: click.HelpFormatter) -> None:
        _relabel_params(self)
        super().format_help(ctx, formatter)

    def invoke(self, ctx: click.Context) -> Any:
        """A bad option value is said in the project's words too, not pydantic's."""
        try:
            return super().invoke(ctx)
        except click.exceptions.BadParameter as bad:
            reworded(bad)
            raise


def reworded(bad: click.exceptions.BadParameter) -> None:
    """Replace typer's message of a value its pydantic coercion refused (`Input should be …`)."""
    from pydantic import ValidationError

    from runner.config.schema_wording import schema_wording

    if isinstance(bad.__cause__, ValidationError):
        first = bad.__cause__.errors(include_url=False)[0]
        written = {**first, "input": _number_or_text(first.get("input"))}
        bad.message = schema_wording(written, [], "").message


def _number_or_text(value: Any) -> Any:
    """A command-line word as the number it spells (`-2` is -2, not '-2'), else itself."""
    for kind in (int, float):
        try:
            return kind(value)
        except (TypeError, ValueError):
            continue
    return value
