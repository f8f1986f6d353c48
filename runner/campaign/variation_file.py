"""A trial's variation read back from a campaign.json: `FILE#trial-N` (the `--variation` of `run`).

campaign.json is written by shelfbot, but a user may pass any file: every way it can be wrong
(missing, not JSON, no such trial, a variation that does not validate) is one VariationError
naming the reference and what is wrong, the valid trial names when the trial is not there.
"""

from __future__ import annotations

import json
from pathlib import Path

from pydantic import ValidationError

from runner.campaign.exceptions import VariationError
from runner.campaign.variation import Variation

SEPARATOR = "#"


def split_ref(ref: str) -> tuple[Path, str]:
    """'DIR/campaign.json#trial-7' -> (DIR/campaign.json, 'trial-7')."""
    path, sep, name = ref.rpartition(SEPARATOR)
    if not sep or not path or not name:
        raise VariationError(ref, "expected FILE#trial-N, e.g. runs/campaign/campaign.json#trial-3")
    return Path(path), name


def _trials(ref: str, path: Path) -> list:
    try:
        content = json.loads(path.read_text(encoding="utf-8"))
    except OSError as error:
        raise VariationError(ref, f"cannot read {path}: {error.strerror or error}") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as error:
        raise VariationError(ref, f"{path} is not JSON: {error}") from None
    trials = content.get("trials") if isinstance(content, dict) else None
    if not isinstance(trials, list):
        raise VariationError(ref, f"{path} is no campaign.json (it has no list of trials)")
    return trials


def _named(trials: list, name: str) -> dict | None:
    return next((t for t in trials if isinstance(t, dict) and t.get("name") == name), None)


def _location(error: ValidationError) -> str:
    """The first error, located and in the project's words (runner.config.schema_wording)."""
    from runner.config.schema_wording import schema_wording

    first = error.errors(include_url=False)[0]
    where = ".".join(str(part) for part in first["loc"])
    said = schema_wording(first, [], str(first["loc"][-1]) if first["loc"] else "")
    return f"variation.{where}: {said.message}" if where else f"variation: {said.message}"


def load_variation(ref: str) -> Variation:
    """The variation of the trial `ref` names; raises VariationError."""
    path, name = split_ref(ref)
    trials = _trials(ref, path)
    trial = _named(trials, name)
    if trial is None:
        names = [t.get("name") for t in trials if isinstance(t, dict)]
        valid = ", ".join(map(str, names)) or "(none)"
        raise VariationError(ref, f"no trial {name!r}; trials: {valid}")
    try:
        return Variation.model_validate(trial.get("variation"))
    except ValidationError as error:
        raise VariationError(ref, _location(error)) from None
