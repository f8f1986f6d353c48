"""Object and gripper pivoting: decay the force to f_nP = k_s f_t / mu, eq. (3.54), Section 3.6."""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import Enum
from typing import NamedTuple

from skills.contact.contact_params import ContactParams
from skills.contact.exceptions import ContactModelError
from skills.contact.grasp_estimator import GraspEstimate
from skills.contact.slipping_avoidance_controller import SlippingAvoidanceController, clamp
from skills.safety_gain import STATIC_SAFETY_GAIN


class PivotingMode(Enum):
    """Active grasp modality."""

    OBJECT_PIVOTING = "object_pivoting"  # decaying towards f_nP, object turns under gravity
    GRIPPER_PIVOTING = "gripper_pivoting"  # holding f_nP while the arm turns about the grasp axis
    SLIPPING_AVOIDANCE = "slipping_avoidance"  # handed back, (3.50)


@dataclass(frozen=True)
class PivotingConfig:
    """time_constant [s] of the object pivot's decay; reach_tolerance [N] declares f_nP reached;
    cor_limit [-] |c~| bound for object pivoting (3.6.1); torque_zero [N m] for gripper
    pivoting (3.6.2, FACTS 0.005); f_min, f_max [N] command limits."""

    k_s: float = STATIC_SAFETY_GAIN
    time_constant: float = 0.5
    reach_tolerance: float = 0.05
    cor_limit: float = 1.0
    torque_zero: float = 0.005
    f_min: float = 1.0
    f_max: float = 10.0

    def __post_init__(self) -> None:
        if not (self.time_constant > 0.0 and self.reach_tolerance > 0.0 and self.k_s >= 1.0):
            raise ContactModelError(
                "PivotingConfig needs time_constant > 0, reach_tolerance > 0, k_s >= 1",
                (self.time_constant, self.reach_tolerance, self.k_s),
            )


class Feasibility(NamedTuple):
    """Whether the maneuver can run as modelled, and why not."""

    feasible: bool
    reason: str


class PivotingCommand(NamedTuple):
    """Commanded f_n [N] (per finger), the target f_nP [N], the mode and the feasibility check."""

    f_n: float
    f_target: float
    mode: PivotingMode
    feasibility: Feasibility


def pivoting_force(f_t: float, mu: float, k_s: float) -> float:
    """f_nP = k_s |f_t| / mu [N], eq. (3.54): holds translation, lets rotation go."""
    return k_s * abs(f_t) / mu


def object_pivoting_feasibility(c_vcor: float, cor_limit: float) -> Feasibility:
    """Section 3.6.1: a force decrease turns the object only if |c~| < 1 (CoR inside the patch)."""
    if abs(c_vcor) < cor_limit:
        return Feasibility(True, "")
    return Feasibility(
        False, f"|c~| = {abs(c_vcor):.3g} >= {cor_limit}: it would translate, not pivot"
    )


def gripper_pivoting_feasibility(tau_n: float, torque_zero: float) -> Feasibility:
    """Section 3.6.2: the friction torque must be ~0 (object hanging vertical) to hold it still."""
    if abs(tau_n) < torque_zero:
        return Feasibility(True, "")
    return Feasibility(
        False, f"|tau_n| = {abs(tau_n):.3g} N m >= {torque_zero}: object would swing"
    )


class PivotingController:
    """Object pivoting: exponential decay of the command to f_nP, then hand-back to slipping avoidance.

    Object pivoting hands back on its own once f_nP is reached; gripper pivoting commands
    f_nP from its start until finish() (the arm's rotation is done).
    """

    def __init__(
        self,
        params: ContactParams,
        config: PivotingConfig = PivotingConfig(),
        slipping_avoidance: SlippingAvoidanceController | None = None,
    ) -> None:
        self.params = params
        self.config = config
        self.slipping_avoidance = slipping_avoidance or SlippingAvoidanceController()
        self.mode = PivotingMode.SLIPPING_AVOIDANCE
        self.f_command = 0.0

    def start(self, mode: PivotingMode, f_n_now: float) -> None:
        """Begin a maneuver from the currently applied force f_n_now [N]."""
        if mode is PivotingMode.SLIPPING_AVOIDANCE:
            raise ContactModelError("start() takes a pivoting mode", mode)
        self.mode = mode
        self.f_command = f_n_now

    def finish(self) -> None:
        """End the maneuver: slipping avoidance takes over at the next step."""
        self._hand_back()

    def _hand_back(self) -> None:
        self.mode = PivotingMode.SLIPPING_AVOIDANCE
        self.slipping_avoidance.reset()

    def _feasibility(self, estimate: GraspEstimate) -> Feasibility:
        if self.mode is PivotingMode.OBJECT_PIVOTING:
            return object_pivoting_feasibility(estimate.c_vcor, self.config.cor_limit)
        if self.mode is PivotingMode.GRIPPER_PIVOTING:
            return gripper_pivoting_feasibility(estimate.tau_n, self.config.torque_zero)
        return Feasibility(True, "")

    def step(self, dt: float, estimate: GraspEstimate) -> PivotingCommand:
        """One sample: object pivoting f <- f_nP + (f - f_nP) e^(-dt/T) (3.6.1); gripper pivoting f = f_nP (3.6.2).

        f_nP = k_s f_t / mu (3.54), limited to [f_min, f_max].
        """
        cfg = self.config
        f_target = clamp(
            pivoting_force(estimate.f_t, self.params.mu, cfg.k_s), cfg.f_min, cfg.f_max
        )
        feasibility = self._feasibility(estimate)
        if self.mode is PivotingMode.SLIPPING_AVOIDANCE:
            command = self.slipping_avoidance.step(dt, estimate)
            return PivotingCommand(command.f_n, command.f_n, self.mode, feasibility)
        if self.mode is PivotingMode.GRIPPER_PIVOTING:
            # 3.6.2 keeps the force *at* f_nP while the arm turns, and 4.1 has f_n follow f_nGP from the
            # switch on (fig. 4.7): no decay, the gripper's own force loop is the only lag. A 0.5 s decay
            # from the slipping-avoidance force held a fast turn (0.75 s legs) for most of its length.
            self.f_command = f_target
        else:  # 3.6.1: the exponential decay is the object pivot itself
            self.f_command = f_target + (self.f_command - f_target) * math.exp(
                -dt / cfg.time_constant
            )
            self.f_command = clamp(self.f_command, cfg.f_min, cfg.f_max)
        mode = self.mode
        if (
            mode is PivotingMode.OBJECT_PIVOTING
            and self.f_command - f_target <= cfg.reach_tolerance
        ):
            self._hand_back()
        return PivotingCommand(self.f_command, f_target, mode, feasibility)
