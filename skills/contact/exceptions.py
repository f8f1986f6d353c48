"""Errors of the soft contact model."""

from runner.api import ShelfbotError


class ContactModelError(ShelfbotError):
    """A contact-model input is outside the model's domain; carries the offending value."""

    def __init__(self, what: str, value: object) -> None:
        super().__init__(f"{what}: got {value!r}")
        self.what = what
        self.value = value
