"""Errors of the built-in skills that are not a named job failure (the servo's live in skills/servo)."""

from __future__ import annotations

from runner.api import ShelfbotError


class NoRubRigError(ShelfbotError):
    """The backend cannot hold a product for the rub (it is no `RubbingBackend`); names its type."""

    def __init__(self, backend: object) -> None:
        self.backend = type(backend).__name__
        super().__init__(
            f"backend {self.backend} cannot hold a product for the rub of appendix B.2 "
            "(it has no rub_rig)"
        )
