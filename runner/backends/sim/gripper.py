"""The WSG-50 parallel gripper as the thesis ran it (appendix C), with its flaws.

Velocity commands reach the fingers only at 50 Hz, commands under 5 mm/s are clipped to
zero by the driver, the fingers follow with a finite bandwidth and stall at the maximum
force. The force a pad carries comes from its penetration into the object: (B.1) turns
penetration into contact radius, (2.24) inverted turns radius into normal force, so the
pad's stiffness is the one its contact patch implies. Grasp-force set-points go through
`GripperForceLoop`, the 50 Hz driver loop closed on the force the fingers measure.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from runner.backends.sim.contact_patch import (
    PadParams,
    force_from_penetration,
    penetration_from_force,
)
from runner.backends.sim.exceptions import SimParameterError


@dataclass(frozen=True)
class GripperParams:
    """command_rate [Hz], dead_band [m/s], max_speed [m/s], time_constant [s] of the finger
    velocity response, max_force [N] per pad (stall), max_width [m], force_gain [m/(s N)],
    reference_cutoff [Hz] of the force reference filter."""

    command_rate: float = 50.0
    dead_band: float = 0.005
    max_speed: float = 0.42
    time_constant: float = 0.01
    max_force: float = 20.0
    max_width: float = 0.11
    force_gain: float = 0.01
    reference_cutoff: float = 50.0

    def __post_init__(self) -> None:
        for name in (
            "command_rate",
            "max_speed",
            "time_constant",
            "max_force",
            "max_width",
            "force_gain",
        ):
            if not getattr(self, name) > 0:
                raise SimParameterError(f"gripper {name} must be > 0", getattr(self, name))

    @staticmethod
    def from_config(gripper) -> GripperParams:
        """From a cell's `gripper:` block (runner.config.cell.GripperConfig).

        The config's max_force is the largest force commanded; the stall force of the
        hardware is twice that (FACTS: 10 N in use, 20 N hard stop).
        """
        return GripperParams(
            command_rate=gripper.command_rate,
            dead_band=gripper.dead_band,
            max_force=2.0 * gripper.max_force,
            max_width=gripper.max_width,
            force_gain=gripper.force_gain,
        )


def dead_band(v: float, band: float) -> float:
    """The driver's clipping: |v| < band [m/s] becomes 0 (appendix C)."""
    return 0.0 if abs(v) < band else v


class Gripper:
    """Two fingers moving symmetrically; `width` [m] is the opening between the unloaded pads."""

    def __init__(self, params: GripperParams, pad: PadParams, width: float) -> None:
        self.params, self.pad = params, pad
        self.width = min(max(width, 0.0), params.max_width)  # [m]
        self.velocity = 0.0  # actual opening rate [m/s]
        self.f_n = 0.0  # normal force on each pad [N]
        self._pending = 0.0  # command waiting for the next interface tick [m/s]
        self._active = 0.0  # command being executed [m/s]
        self._to_tick = 0.0  # time to the next interface tick [s]
        self._follow: dict[float, float] = {}  # by step dt [s]: 1 - exp(-dt / time_constant) [-]

    def command_velocity(self, v: float) -> None:
        """Opening rate [m/s] (> 0 opens); taken at the next 50 Hz tick, then dead-banded."""
        if not math.isfinite(v):
            raise SimParameterError("gripper velocity command must be finite", v)
        self._pending = v

    def tick_due(self, dt: float) -> bool:
        """True when the interface latches a command within the next `dt` [s]."""
        return self._to_tick <= dt * 0.5

    def step(self, dt: float, thickness: float | None) -> None:
        """Advance dt [s]; thickness [m] of the object between the pads, None when empty."""
        if self.tick_due(dt):
            p = self.params
            self._active = max(
                -p.max_speed, min(p.max_speed, dead_band(self._pending, p.dead_band))
            )
            self._to_tick += 1.0 / p.command_rate
        self._to_tick -= dt
        follow = self._follow.get(dt)
        if follow is None:  # the steps come in one or two sizes: each one's factor once
            follow = self._follow[dt] = -math.expm1(-dt / self.params.time_constant)
        self.velocity += (self._active - self.velocity) * follow
        self.width = min(max(self.width + self.velocity * dt, 0.0), self.params.max_width)
        self.f_n = 0.0 if thickness is None else self._contact(thickness)

    def _contact(self, thickness: float | None) -> float:
        """Pad force from penetration; at the stall force the fingers stop."""
        if thickness is None or self.width >= thickness:
            return 0.0
        f = force_from_penetration((thickness - self.width) / 2.0, self.pad)
        if f > self.params.max_force:
            self.width = thickness - 2.0 * penetration_from_force(self.params.max_force, self.pad)
            self.velocity = max(self.velocity, 0.0)
            f = self.params.max_force
        return f


class GripperForceLoop:
    """The driver's 50 Hz grasp-force loop: filtered reference, velocity from the force error."""

    def __init__(self, params: GripperParams) -> None:
        self.params = params
        self.f_ref = 0.0  # filtered reference [N]

    def reset(self, f_measured: float) -> None:
        """Start the filter at the current force [N] (no jump on engagement)."""
        self.f_ref = f_measured

    def update(self, f_set: float, f_measured: float) -> float:
        """Opening rate command [m/s] for set-point f_set [N] and measured pad force [N]."""
        p = self.params
        alpha = 1.0 - math.exp(-2.0 * math.pi * p.reference_cutoff / p.command_rate)
        self.f_ref += alpha * (f_set - self.f_ref)
        return -p.force_gain * (self.f_ref - f_measured)
