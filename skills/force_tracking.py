"""The force the pads measure brought to what the grasp law asks, past the gripper's dead band.

The WSG-50's force loop runs on the fingers' measured force at 50 Hz and sends an opening rate
proportional to the force error, which its driver clips to zero under 5 mm/s (appendix C): with
a gain of 0.01 m/(s N) a force error under 0.5 N is never acted on. The fingers' own lag makes
the force overshoot into that band, so the force the pads hold sits anywhere up to the band off
the set-point: measured on the simulator, a gripper pivot commanding f_nP = 1.57 N held 1.15 N,
25 % under (3.54), and P_B slid 4.5 cm down the pads and out of them; in slipping avoidance the
force sat up to 0.45 N off k_s f_nLS (3.49), a margin of k_s = 1.1 gone at 4-5 N.

The grasp controller closes an outer loop on the measured force: an integral of the error shifts
the set-point it sends, bounded by twice the band (so that it cannot wind up).
"""

from __future__ import annotations

from dataclasses import dataclass

from skills.exceptions import ForceTrackingError


@dataclass(frozen=True)
class ForceTrackingConfig:
    """resolution [N]: the force error the gripper's loop ignores (dead band / force gain);
    time_constant [s]: of the outer integral; the shift is bounded by bound_factor resolutions."""

    resolution: float
    time_constant: float = 0.2
    bound_factor: float = 2.0

    def __post_init__(self) -> None:
        if not (self.resolution >= 0.0 and self.time_constant > 0.0 and self.bound_factor >= 0.0):
            raise ForceTrackingError(self.resolution, self.time_constant, self.bound_factor)

    @property
    def bound(self) -> float:
        """The largest shift of the set-point [N]."""
        return self.bound_factor * self.resolution


class ForceTracker:
    """Integral of (desired - measured) force added to the set-point; none when resolution is 0."""

    def __init__(self, config: ForceTrackingConfig) -> None:
        self.config = config
        self.shift = 0.0  # [N] added to the desired force

    def command(self, f_desired: float, f_measured: float, dt: float) -> float:
        """The set-point [N] for `f_desired` [N], the pads measuring `f_measured` [N], dt [s] on."""
        cfg = self.config
        shift = self.shift + (f_desired - f_measured) * dt / cfg.time_constant
        self.shift = min(max(shift, -cfg.bound), cfg.bound)
        return f_desired + self.shift
