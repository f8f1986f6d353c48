"""The run folder `<out>/<timestamp>/`: `<out>` checked before planning, made once all has loaded."""

from __future__ import annotations

import os
from datetime import UTC, datetime
from pathlib import Path

from runner.exceptions import OutputFolderError

RUNS = "runs"  # the default output folder, below the project root


def _existing_ancestor(path: Path) -> Path:
    """The nearest of path and its parents that exists (as anything, even a broken link)."""
    for candidate in (path, *path.parents):
        if candidate.exists() or candidate.is_symlink():
            return candidate
    return Path(path.anchor or ".")


def _not_a_folder(path: Path) -> str:
    broken_link = path.is_symlink() and not path.exists()
    return "a broken symbolic link" if broken_link else "a file, not a folder"


def _writable(folder: Path) -> bool:
    """Entries can be created in the folder (write and search permission for this process)."""
    return os.access(folder, os.W_OK | os.X_OK)


def output_problem(out: Path) -> str | None:
    """Why run folders cannot be made below `out`, or None when they can; creates nothing."""
    found = _existing_ancestor(out.absolute())
    if found == out.absolute():
        if not found.is_dir():
            return f"it is {_not_a_folder(found)}"
        return None if _writable(found) else "not writable (permission denied)"
    if not found.is_dir():
        return f"cannot be created: {found} is {_not_a_folder(found)}"
    return None if _writable(found) else f"cannot be created: {found} is not writable"


def check_output(out: Path) -> Path:
    """out, once it is known that run folders can be made below it; raises OutputFolderError."""
    problem = output_problem(out)
    if problem is not None:
        raise OutputFolderError(out, problem)
    return out


def new_run_dir(base: Path, now: datetime | None = None) -> Path:
    """Create and return a fresh `base/<UTC timestamp>` folder (suffixed when taken)."""
    stamp = (now or datetime.now(UTC)).strftime("%Y%m%d-%H%M%S")
    check_output(base)
    for n in range(1000):
        folder = base / (stamp if n == 0 else f"{stamp}-{n}")
        try:
            folder.mkdir(parents=True)
            return folder
        except FileExistsError:
            continue
        except OSError as error:  # changed since the check (or a read-only file system)
            raise OutputFolderError(base, error.strerror or str(error)) from error
    raise OutputFolderError(base, f"no free run folder for {stamp}")
