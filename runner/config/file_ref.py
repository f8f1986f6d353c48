"""File references inside configs: relative to the file that makes them, never out of the root."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, NamedTuple

from pydantic import AfterValidator, Field, ValidationInfo
from pydantic_core import PydanticCustomError


class RefContext(NamedTuple):
    """Where a config file lives and the root folder its references must stay inside."""

    base_dir: Path
    root: Path


def _resolve(value: Path, info: ValidationInfo, *, must_exist: bool, hint: str) -> Path:
    context = (info.context or {}).get("refs")
    if context is None:  # built in code, not loaded from a file: take the path as given
        return value
    path = (context.base_dir / value).resolve()
    root = context.root.resolve()
    if not path.is_relative_to(root):
        raise PydanticCustomError(
            "file_escapes_root",
            "path {path} escapes the root folder {root}",
            {"path": repr(str(value)), "root": str(root)},
        )
    if must_exist and not path.is_file():
        raise PydanticCustomError(
            "file_not_found",
            "file not found: {ref} (looked for {path}){hint}",
            {"ref": repr(str(value)), "path": str(path), "hint": hint},
        )
    return path


def _existing(value: Path, info: ValidationInfo) -> Path:
    return _resolve(value, info, must_exist=True, hint="")


def _image(value: Path, info: ValidationInfo) -> Path:
    return _resolve(
        value, info, must_exist=True, hint="; it is the camera view at the pre-grasp pose"
    )


def _maybe(value: Path, info: ValidationInfo) -> Path:
    return _resolve(value, info, must_exist=False, hint="")


FileRef = Annotated[Path, Field(strict=False), AfterValidator(_existing)]
"""An existing file, relative to the referring file."""

ImageRef = Annotated[Path, Field(strict=False), AfterValidator(_image)]
"""A reference image that `shelfbot objects capture` renders when missing."""

FolderRef = Annotated[Path, Field(strict=False), AfterValidator(_maybe)]
"""A file or folder inside the root that need not exist yet."""
