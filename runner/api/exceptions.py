"""Errors of the backend contract: what the executor catches when the robot (real or simulated) refuses."""

from __future__ import annotations

from runner.exceptions import ShelfbotError


class BackendError(ShelfbotError):
    """Root of every backend error."""


class UnknownFrameError(BackendError):
    """A frame, finger or joint name the backend does not know; lists the valid names."""

    def __init__(self, name: str, valid: list[str]) -> None:
        super().__init__(f"unknown name {name!r}; valid names: {', '.join(sorted(valid))}")
        self.name = name
        self.valid = list(valid)


class CommandError(BackendError):
    """A command the backend cannot execute (wrong shape, non-finite, out of range)."""

    def __init__(self, message: str, value: object) -> None:
        super().__init__(f"{message}: {value!r}")
        self.value = value


class BackendConnectionError(BackendError):
    """A backend could not connect to (or cleanly close) its robot; names the backend."""

    def __init__(self, backend: str, message: str) -> None:
        super().__init__(f"backend {backend!r}: {message}")
        self.backend = backend


class StageResultError(ShelfbotError):
    """A stage built a StageResult the contract does not allow (untyped metrics, a bad pose)."""

    def __init__(self, message: str, value: object) -> None:
        super().__init__(f"{message}: {value!r}")
        self.value = value
