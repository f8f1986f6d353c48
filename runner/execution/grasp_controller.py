"""The grasp controller as the executor sees it: a wrench-in, force-out loop with a modality switch.

The runner knows no friction law: the skills (skills/slipping_avoidance.py) implement this
protocol on top of the contact model and hand an instance to the executor through the
stage context. Modality numbers are those of (4.3): 0 slipping avoidance, 1 pivoting.
"""

from __future__ import annotations

from typing import NamedTuple, Protocol, runtime_checkable

from runner.api.observations import FingerWrench


class GraspSample(NamedTuple):
    """What one controller step saw and decided (the signals of figure 4.21).

    f_t [N] tangential and tau_n [N m] torsional friction of the whole grasp (B.6)-(B.7);
    f_nd [N] dynamic contribution |C_d ω̂| (3.51); f_n [N] commanded grasp force per pad;
    c_tilde [-] normalised CoR (2.80); omega_hat [rad/s] observer slip rate (3.32); modality 0/1.
    """

    f_t: float
    tau_n: float
    f_nd: float
    f_n: float
    c_tilde: float
    omega_hat: float
    modality: int


@runtime_checkable
class GraspController(Protocol):
    """Runs on every tactile sample while the object is held."""

    def step(self, dt: float, left: FingerWrench, right: FingerWrench) -> float:
        """Grasp force set-point f_n [N] per pad from both fingers' latest samples dt [s] apart."""
        ...

    def set_modality(self, modality: int, maneuver: str = "") -> None:
        """Switch to modality m (0 slipping avoidance, 1 pivoting); maneuver names the pivot kind."""
        ...

    def ready(self) -> bool:
        """The current modality's force is established (pivoting: decayed to its target)."""
        ...

    @property
    def state(self) -> GraspSample:
        """The latest step's signals, for logging."""
        ...
