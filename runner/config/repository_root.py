"""The folder CI tools resolve file paths against: the git work tree, else the project root."""

from __future__ import annotations

from pathlib import Path


def repository_root(path: Path) -> Path:
    """The nearest ancestor of `path` holding `.git` (a folder, or a worktree's file); failing
    that, the project root of runner.config.loader.find_root."""
    from runner.config.loader import find_root

    start = path.resolve()
    for folder in (start, *start.parents):
        if (folder / ".git").exists():
            return folder
    return find_root(path)


def relative_to_root(path: Path, root: Path) -> str:
    """`path` as a POSIX path relative to `root` when inside it, else absolute."""
    resolved = path.resolve()
    if resolved.is_relative_to(root):
        return resolved.relative_to(root).as_posix()
    return resolved.as_posix()
