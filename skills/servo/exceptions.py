"""Errors of the visual servo: each names what failed and carries the numbers that failed."""

from __future__ import annotations

from pathlib import Path

from runner.api import ShelfbotError


class VisualServoError(ShelfbotError):
    """Root of every visual-servo error."""


class TooFewKeypointsError(VisualServoError):
    """Fewer matched 3D keypoints than a run may use (4.3.1: far views match few keypoints)."""

    kind = "too_few_keypoints"

    def __init__(self, found: int, needed: int, runs: int) -> None:
        super().__init__(
            f"visual servo matched {found} keypoints, needs {needed} (after {runs} run(s))"
        )
        self.found, self.needed, self.runs = found, needed, runs


class ServoNotConvergedError(VisualServoError):
    """The feature error stayed above the tolerance after every run."""

    kind = "servo_not_converged"

    def __init__(self, error: float, tolerance: float, runs: int) -> None:
        super().__init__(
            f"visual servo ended at a feature error of {error * 1e3:.2f} mm after {runs} run(s); "
            f"tolerance {tolerance * 1e3:.2f} mm"
        )
        self.error, self.tolerance, self.runs = error, tolerance, runs


class ReferenceViewError(VisualServoError):
    """A pre-grasp reference image or depth file is missing or unreadable."""

    def __init__(self, path: Path | None, message: str) -> None:
        super().__init__(f"{path}: {message}" if path else message)
        self.path = path
