"""The end of a gripper pivot: f_nP held on until the object has stopped turning in the fingers.

The 4.1 switch hands a gripper pivot back to slipping avoidance once the planned hanging angle
stops changing, i.e. when the arm has stopped. The object lags the turning fingers (the patch
slides with a friction torque that drags it along) and is still catching up at that moment:
measured on the table 4.1 program (seed 3, slow), P_B turned at 0.17 rad/s in the fingers when
the switch came, and slipping avoidance's force rise froze it there, off vertical. Holding f_nP
(3.54) a little longer lets gravity finish the pivot: the settling ends once the observer's
rotation rate omega-hat, low-passed, is under a floor (stuck or hanging), or after a bound so
that the next motion never starts at the pivoting force.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from skills.exceptions import PivotSettlingError


@dataclass(frozen=True)
class PivotSettlingConfig:
    """omega_floor [rad/s]: a filtered omega-hat under it has stopped; time_constant [s] of that
    low-pass; longest [s]: the bound on the dwell after the switch; 0 disables it."""

    omega_floor: float = 0.02
    time_constant: float = 0.05
    longest: float = 0.3

    def __post_init__(self) -> None:
        if not (self.omega_floor > 0.0 and self.time_constant > 0.0 and self.longest >= 0.0):
            raise PivotSettlingError(self.omega_floor, self.time_constant, self.longest)


class PivotSettling:
    """Whether a gripper pivot whose arm motion has ended is still settling, sample by sample."""

    def __init__(self, config: PivotSettlingConfig = PivotSettlingConfig()) -> None:
        self.config = config
        self.active = False
        self.elapsed = 0.0  # [s] since the switch back
        self.omega = 0.0  # low-passed omega-hat [rad/s]

    def begin(self, omega_hat: float) -> None:
        """The switch back has come; the latest omega-hat [rad/s] seeds the filter."""
        self.active, self.elapsed, self.omega = self.config.longest > 0.0, 0.0, omega_hat

    def step(self, dt: float, omega_hat: float) -> bool:
        """One sample dt [s] on: True while the object still turns and the bound is not reached."""
        if not self.active:
            return False
        cfg = self.config
        a = math.exp(-dt / cfg.time_constant)
        self.omega = a * self.omega + (1.0 - a) * omega_hat
        self.elapsed += dt
        self.active = abs(self.omega) >= cfg.omega_floor and self.elapsed < cfg.longest
        return self.active
