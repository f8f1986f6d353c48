"""Errors of a campaign: a variation that cannot be read or applied, no Ray, a lost worker."""

from __future__ import annotations

from runner.exceptions import ShelfbotError


class CampaignError(ShelfbotError):
    """Root of every campaign error."""


class VariationError(CampaignError):
    """A `FILE#trial-N` reference naming no trial of a readable campaign.json."""

    def __init__(self, ref: str, problem: str) -> None:
        super().__init__(f"{ref}: {problem}")
        self.ref = ref
        self.problem = problem


class RayMissingError(CampaignError):
    """--ray was given but the optional extra is not installed."""

    def __init__(self, address: str) -> None:
        super().__init__(f"--ray {address}: ray is not installed; pip install 'shelfbot[ray]'")
        self.address = address


class TrialLostError(CampaignError):
    """A trial's worker died (killed, out of memory) before it returned."""

    def __init__(self, trial: int, why: str) -> None:
        super().__init__(f"trial-{trial}: its worker was lost ({why})")
        self.trial = trial
        self.why = why


class SpreadError(CampaignError):
    """A spread bound that is negative or not finite."""

    def __init__(self, field: str, value: float) -> None:
        super().__init__(f"{field}: must be a finite number >= 0, got {value}")
        self.field = field
        self.value = value


class VariationMismatchError(CampaignError):
    """A variation names jobs or products the task does not have."""

    def __init__(self, what: str, unknown: list[str], valid: list[str]) -> None:
        super().__init__(
            f"the variation names {what} {', '.join(unknown)} the task does not have; "
            f"the task's {what}: {', '.join(valid)}"
        )
        self.what = what
        self.unknown = unknown
        self.valid = valid
