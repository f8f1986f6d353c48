"""Strict JSON: what shelfbot writes parses in any JSON reader (no NaN, no Infinity).

The convention: a number without a finite value is written as `null`, and the key `<name>_reason`
beside it says why — the producer's reason (`Undefined("nothing executed")`), else
`"not finite: nan"` (or `inf`, `-inf`). In a list the entry becomes `null` and the list's own key
gets the reason `"not finite at [i, ...]"`. A reason key the producer already wrote is kept.
"""

from __future__ import annotations

import json
import math
import numbers
import os
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from runner.exceptions import FileWriteError

REASON_SUFFIX = "_reason"


@dataclass(frozen=True)
class Undefined:
    """A number that has no value, and why; written as null beside `<key>_reason`."""

    reason: str


def number(value: float, reason: str) -> float | Undefined:
    """value when it is finite, else Undefined(reason)."""
    return value if math.isfinite(value) else Undefined(reason)


def _why(value: Any) -> str | None:
    """Why value cannot be a JSON number, or None when it can (or is no number)."""
    if isinstance(value, Undefined):
        return value.reason
    real = isinstance(value, numbers.Real) and not isinstance(
        value, numbers.Integral
    )  # numpy's too
    if real and not math.isfinite(value):
        return f"not finite: {float(value)}"
    return None


def _strict_list(values: list | tuple) -> tuple[list, str | None]:
    """The list with non-finite entries (at any depth) as None; the reason names their indices."""
    out, bad = [], []
    for i, value in enumerate(values):
        value, why = _strict_value(value)
        out.append(value)
        if why is not None:
            bad.append(i)
    return out, (f"not finite at {bad}" if bad else None)


def _strict_value(value: Any) -> tuple[Any, str | None]:
    """(strict value, reason its key needs or None)."""
    why = _why(value)
    if why is not None:
        return None, why
    if isinstance(value, dict):
        return strict(value), None
    if isinstance(value, (list, tuple)):
        return _strict_list(value)
    return value, None


def strict(content: dict) -> dict:
    """A copy of content with every non-finite number replaced by null and its reason beside it."""
    out: dict = {}
    reasons: dict[str, str] = {}
    for key, value in content.items():
        out[key], why = _strict_value(value)
        if why is not None:
            reasons[f"{key}{REASON_SUFFIX}"] = why
    for key, why in reasons.items():
        out.setdefault(key, why)
    return out


def dumps(content: dict, **kwargs: Any) -> str:
    """json.dumps of strict(content); raises ValueError rather than ever writing NaN."""
    return json.dumps(strict(content), allow_nan=False, **kwargs)


def write_json(path: Path, content: dict) -> Path:
    """Write strict JSON through a temporary file and a rename: a reader never sees half a file."""
    return write_file(path, (dumps(content, indent=2) + "\n").encode("utf-8"))


def write_file(path: Path, data: bytes) -> Path:
    """Write data through a temporary file and a rename: a reader never sees half a file."""
    try:
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    except OSError as exc:
        raise FileWriteError(path, exc.strerror or str(exc)) from None
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.chmod(tmp, 0o644)  # mkstemp makes it private; a result is for all who can read the run
        os.replace(tmp, path)
    except OSError as exc:  # a full disk or a quota: one line naming the file, nothing half-written
        Path(tmp).unlink(missing_ok=True)
        raise FileWriteError(path, exc.strerror or str(exc)) from None
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path
