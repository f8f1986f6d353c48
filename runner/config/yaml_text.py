"""The text of a YAML file: within the size limit, UTF-8 and printable, or a located error."""

from __future__ import annotations

import unicodedata
from collections.abc import Iterator
from pathlib import Path

import yaml

from runner.config.exceptions import ConfigError, ConfigIssue
from runner.config.yaml_limits import YamlLimits
from runner.config.yaml_loader import YamlLoader
from runner.config.yaml_position import DataPath, format_path, text_position

# What PyYAML's reader refuses; checked here first so that the error can be located.
NON_PRINTABLE = yaml.reader.Reader.NON_PRINTABLE


def read_text(path: Path, limits: YamlLimits) -> str:
    """The text of `path`; ConfigError if unreadable, over max_bytes, not UTF-8 or unprintable."""
    data = _read_bytes(path, limits)
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise _not_utf8(path, data, exc.start, limits) from None
    bad = NON_PRINTABLE.search(text)
    if bad:
        raise _unprintable(path, text, bad.start(), limits)
    return text


def _read_bytes(path: Path, limits: YamlLimits) -> bytes:
    # The size is checked before reading, and no more than one byte past the limit is ever read,
    # so a huge file costs nothing and one growing meanwhile is still caught.
    try:
        size = path.stat().st_size
        data = b"" if size > limits.max_bytes else _head(path, limits.max_bytes + 1)
    except OSError as exc:
        unreadable = ConfigIssue(path, 1, 1, "", f"cannot read file: {exc}", "file.unreadable")
        raise ConfigError([unreadable]) from exc
    size = max(size, len(data))
    if size > limits.max_bytes:
        raise limits.too_large(path, size)
    return data


def _head(path: Path, size: int) -> bytes:
    """The first `size` [bytes] of `path`."""
    with path.open("rb") as stream:
        return stream.read(size)


def _not_utf8(path: Path, data: bytes, start: int, limits: YamlLimits) -> ConfigError:
    index = len(data[:start].decode("utf-8"))
    message = f"byte 0x{data[start]:02X} is not UTF-8; save the file as UTF-8"
    text = data.decode("utf-8", errors="replace")
    return _located(path, text, index, message, limits, "yaml.encoding")


def _unprintable(path: Path, text: str, index: int, limits: YamlLimits) -> ConfigError:
    code = ord(text[index])
    kind = "control character" if unicodedata.category(text[index]) == "Cc" else "character"
    escape = f"\\x{code:02X}" if code <= 0xFF else f"\\u{code:04X}"
    message = (
        f"{kind} U+{code:04X} is not allowed in YAML; remove it or write it as "
        f'"{escape}" inside double quotes'
    )
    return _located(path, text, index, message, limits, "yaml.character")


def _located(
    path: Path, text: str, index: int, message: str, limits: YamlLimits, rule: str
) -> ConfigError:
    line, col = text_position(text, index)
    field_path = _field_at(path, text, index, limits)
    return ConfigError([ConfigIssue(path, line, col, field_path, message, rule)])


def _field_at(path: Path, text: str, index: int, limits: YamlLimits) -> str:
    """The field holding character `index`, found in the text with unprintables blanked; else ''."""
    loader = YamlLoader(NON_PRINTABLE.sub(" ", text), path, limits)
    try:
        node = loader.get_single_node()
    except (yaml.YAMLError, ConfigError):
        return ""
    finally:
        loader.dispose()
    return format_path(_path_to(node, index, limits.max_depth)) if node is not None else ""


def _path_to(node: yaml.Node, index: int, max_depth: int) -> DataPath:
    path: DataPath = ()
    for _ in range(max_depth):  # an alias may lead back to an ancestor: never loop forever
        inner = next(
            (
                (part, child)
                for part, child in _parts(node)
                if child is not node and _spans(child, index)
            ),
            None,
        )
        if inner is None:
            break
        path, node = path + (inner[0],), inner[1]
    return path


def _parts(node: yaml.Node) -> Iterator[tuple[str | int, yaml.Node]]:
    if isinstance(node, yaml.MappingNode):
        for key, value in node.value:
            if isinstance(key, yaml.ScalarNode):
                yield key.value, key
                yield key.value, value
    elif isinstance(node, yaml.SequenceNode):
        yield from enumerate(node.value)


def _spans(node: yaml.Node, index: int) -> bool:
    # The end is included: a character blanked right after a value still belongs to it.
    return node.start_mark.index <= index <= node.end_mark.index
