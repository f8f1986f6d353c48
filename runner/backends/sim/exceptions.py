"""Errors of the embedded simulator."""

from __future__ import annotations

from runner.api.exceptions import BackendError


class SimError(BackendError):
    """Root of the simulator's errors."""


class SimParameterError(SimError):
    """A physical parameter of the plant is out of its meaningful range."""

    def __init__(self, message: str, value: object) -> None:
        super().__init__(f"{message}: {value!r}")
        self.value = value
