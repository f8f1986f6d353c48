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


class ForceTrackingError(ShelfbotError):
    """A force-tracking configuration out of range; carries its resolution [N], time constant [s]
    and bound factor [-]."""

    def __init__(self, resolution: float, time_constant: float, bound_factor: float) -> None:
        self.resolution, self.time_constant, self.bound_factor = (
            resolution,
            time_constant,
            bound_factor,
        )
        super().__init__(
            "force tracking needs resolution >= 0, time_constant > 0, bound_factor >= 0, got "
            f"{resolution}, {time_constant}, {bound_factor}"
        )


class PivotSettlingError(ShelfbotError):
    """A pivot-settling configuration out of range; carries its omega floor [rad/s], time
    constant [s] and longest dwell [s]."""

    def __init__(self, omega_floor: float, time_constant: float, longest: float) -> None:
        self.omega_floor, self.time_constant, self.longest = omega_floor, time_constant, longest
        super().__init__(
            "pivot settling needs omega_floor > 0, time_constant > 0, longest >= 0, got "
            f"{omega_floor}, {time_constant}, {longest}"
        )
