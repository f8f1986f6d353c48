"""The grasp controller the executor runs (runner.execution.GraspController) on the contact model.

Modality 0 is slipping avoidance (3.50); modality 1 decays the force to f_nP = k_s f_t / μ
(3.54): object pivoting for a vertical-object pivot (it hands itself back once f_nP is
reached), gripper pivoting otherwise (f_nP held until the modality returns to 0 and the
object has stopped turning in the fingers: skills/pivot_settling.py).
It knows what the thesis' controller knows: the product's μ, β_A and the cell's pad
parameters; never the simulator's truth.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from runner.api import FingerWrench
from runner.api.motion import PIVOTING, SLIPPING_AVOIDANCE, GraspSample
from skills.contact import (
    ContactParams,
    GraspEstimator,
    LimitSurface,
    PivotingConfig,
    PivotingController,
    PivotingMode,
    SlippingAvoidanceConfig,
    SlippingAvoidanceController,
)
from skills.contact.cor_solver import CorSolverConfig
from skills.contact.slip_observer import WrenchMeasurement
from skills.contact.slipping_avoidance_controller import clamp
from skills.contact.two_fingers import combine_finger_floats
from skills.force_tracking import ForceTracker, ForceTrackingConfig
from skills.pivot_settling import PivotSettling, PivotSettlingConfig

OBJECT_PIVOT = "vertical_object_pivot"  # Segment.kind of Algorithm 1's vertical object pivot
# Observer steps per 500 Hz tactile sample. Its slider has J/(1+l) = 1.1e-5 kg m^2 on σ0 = 50 N m/rad,
# a 2100 rad/s mode: RK4 at 2 ms (ω dt = 4.3) diverges, at 1 ms (2.1) it is stable. FACTS: the
# author ran the observer at 1-2 kHz.
OBSERVER_SUBSTEPS = 2
# In-hand slip faster than this is not physical [rad/s]. The observer spikes (1e20 rad/s for one
# sample) when the CoR jumps between the saturated branch (|c~| = 100) and the patch; such a
# sample is dropped and the observer restarted from rest instead of feeding C_d(s) with it.
OMEGA_PLAUSIBLE = 50.0
REACHED = 0.1  # share of f_nP within which the decay counts as done [-]


@dataclass(frozen=True)
class GraspControlConfig:
    """Everything the controller is built from: contact params, both laws, observer σ0 [N m/rad]."""

    contact: ContactParams
    slipping_avoidance: SlippingAvoidanceConfig
    pivoting: PivotingConfig
    sigma0: float = 50.0
    force_resolution: float = 0.0  # smallest force error the gripper's force loop acts on [N]
    torque_noise: float = 0.0  # the sensors' torque noise [N m]: the floor of "tau_n ~ 0"
    torque_scale: float = 1.0  # measured over modelled friction torque (B.2) [-]
    settling: PivotSettlingConfig = PivotSettlingConfig()  # a gripper pivot's end

    @staticmethod
    def from_configs(
        product, cell, k_s: float, k_d: float, p_d: float, z_d: float
    ) -> GraspControlConfig:
        """From a product (its believed μ, β_A), a cell (pad, force limits) and the law's gains."""
        pad, gripper = cell.pad, cell.gripper  # the controller's beliefs, never cell.sim
        contact = ContactParams(
            mu=product.mu, beta_A=product.beta_A, delta=pad.delta, gamma=pad.gamma, k=pad.k
        )
        limits = {"f_min": gripper.min_force, "f_max": gripper.max_force}
        return GraspControlConfig(
            contact,
            SlippingAvoidanceConfig(k_s=k_s, k_d=k_d, z_d=z_d, p_d=p_d, **limits),
            PivotingConfig(k_s=k_s, **limits),
            pad.sigma0,
            gripper.dead_band / gripper.force_gain,
            cell.tactile.torque_noise,
            cell.tactile.torque_scale,
        )


def grasp_measurement(left: FingerWrench, right: FingerWrench, frames: Callable[[str], np.ndarray]):
    """Both fingers combined (B.6)-(B.8) in the grasp frame: the GraspWrench of the whole grasp."""
    fl, tl = pad_on_object(left, frames("left"))
    fr, tr = pad_on_object(right, frames("right"))
    return combine_finger_floats(fl, tl, fr, tr)


def pad_on_object(wrench: FingerWrench, T_grasp_finger: np.ndarray) -> tuple[list[float], float]:
    """pad_wrench_on_object's force (3,) [N] and torque about the grasp z [N m], as floats.

    The very operations of runner.api.pad_wrench_on_object (so the same numbers), without the
    arrays it returns and combine_fingers unpacks again, nor the torque's x, y that (B.7) drops.
    """
    (r0, r1, r2, _) = T_grasp_finger.tolist()
    (fx, fy, fz), (tx, ty, tz) = wrench.force.tolist(), wrench.torque.tolist()
    f = [
        -(r0[0] * fx + r0[1] * fy + r0[2] * fz),
        -(r1[0] * fx + r1[1] * fy + r1[2] * fz),
        -(r2[0] * fx + r2[1] * fy + r2[2] * fz),
    ]
    return f, -(r2[0] * tx + r2[1] * ty + r2[2] * tz) + r0[3] * f[1] - r1[3] * f[0]


class ModalGraspController:
    """Estimator (CoR, observer, f_nLS) + slipping avoidance + pivoting, switched by modality (4.3)."""

    def __init__(
        self,
        config: GraspControlConfig,
        frames: Callable[[str], np.ndarray],
        ls: LimitSurface | None = None,
    ) -> None:
        self.config = config
        self.frames = frames  # Backend.T_grasp_finger
        self.estimator = GraspEstimator(
            config.contact,
            ls,
            sigma0=config.sigma0,
            fingers=2,
            cor_config=CorSolverConfig(torque_eps=config.torque_noise),
        )
        self.slipping_avoidance = SlippingAvoidanceController(config.slipping_avoidance)
        self.pivoting = PivotingController(config.contact, config.pivoting, self.slipping_avoidance)
        self.modality = SLIPPING_AVOIDANCE
        self._state = GraspSample(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, SLIPPING_AVOIDANCE)
        self._target = 0.0  # f_nP of the latest pivoting step [N]
        self._f_measured = 0.0  # the pads' latest measured normal force, per pad [N]
        self.rejected = 0  # observer samples dropped as implausible (see OMEGA_PLAUSIBLE)
        self.tracker = ForceTracker(ForceTrackingConfig(config.force_resolution))
        self.settling = PivotSettling(config.settling)

    @property
    def state(self) -> GraspSample:
        """Signals of the latest step (figure 4.21)."""
        return self._state

    def set_modality(self, modality: int, maneuver: str = "") -> None:
        """0: slipping avoidance (3.50); 1: decay to f_nP (3.54), object or gripper pivoting."""
        if modality == self.modality:
            return
        self.modality = modality
        if modality == PIVOTING:
            mode = (
                PivotingMode.OBJECT_PIVOTING
                if maneuver == OBJECT_PIVOT
                else PivotingMode.GRIPPER_PIVOTING
            )
            self.settling.active = False
            self.pivoting.start(mode, self._state.f_n)
        elif self.pivoting.mode is PivotingMode.GRIPPER_PIVOTING:
            self.settling.begin(self._state.omega_hat)  # f_nP on until the object stops turning
            if not self.settling.active:
                self.pivoting.finish()
        # An object pivot ends itself: slipping avoidance comes back once the decay reaches f_nP
        # (3.6.1), not when the plan's hold segment (or its per-sample switch) says 0 first.

    def ready(self) -> bool:
        """The modality's force is established: always for slipping avoidance, f_nP reached for pivoting.

        An object pivot is ready when it has handed itself back (its decay reached f_nP, 3.6.1): a
        looser test here let the next segment move the arm while the force was still at f_nP.
        A gripper pivot commands f_nP at once (3.6.2), so the force the pads measure is judged:
        f_nP follows the measured f_t, whose noise moves it by a few hundredths of a newton, and
        the gripper's force loop does not act on errors under its resolution (appendix C: 5 mm/s
        dead band), so reached is within the largest of REACHED f_nP, the configured tolerance
        and that resolution.
        """
        mode, cfg = self.pivoting.mode, self.config
        if mode is PivotingMode.SLIPPING_AVOIDANCE:
            return True
        if mode is PivotingMode.OBJECT_PIVOTING or self.settling.active:
            return False
        tolerance = max(cfg.pivoting.reach_tolerance, REACHED * self._target, cfg.force_resolution)
        return self._f_measured - self._target <= tolerance

    def step(self, dt: float, left: FingerWrench, right: FingerWrench) -> float:
        """Grasp force per pad [N] from one pair of tactile samples dt [s] apart."""
        w = grasp_measurement(left, right, self.frames)
        share = w.per_finger()
        # The sensors' torque read on the model's scale (B.2, skills.torsional_rub).
        tau_n = share.tau_n / self.config.torque_scale
        measurement = WrenchMeasurement(share.f_t, tau_n, share.f_n)
        self._f_measured = share.f_n
        est = self.estimator.step(dt, measurement, OBSERVER_SUBSTEPS)
        if not abs(est.omega_hat) <= OMEGA_PLAUSIBLE:
            self.estimator.observer.reset()
            self.rejected += 1
            est = est._replace(omega_hat=0.0)
        self._end_settled(dt, est.omega_hat)
        if self.pivoting.mode is PivotingMode.SLIPPING_AVOIDANCE:
            command = self.slipping_avoidance.step(dt, est)
            f_n, f_nd = command.f_n, command.f_dynamic
        else:
            command = self.pivoting.step(dt, est)
            f_n, f_nd, self._target = command.f_n, 0.0, command.f_target
        # An object pivot hands itself back once f_nP is reached: log the modality actually running.
        running = (
            SLIPPING_AVOIDANCE
            if self.pivoting.mode is PivotingMode.SLIPPING_AVOIDANCE
            else PIVOTING
        )
        self._state = GraspSample(w.f_t, w.tau_n, f_nd, f_n, est.c_tilde, est.omega_hat, running)
        return self._set_point(f_n, share.f_n, dt, running)

    def _end_settled(self, dt: float, omega_hat: float) -> None:
        """Hand a gripper pivot whose switch back has come to slipping avoidance once settled."""
        if self.modality == PIVOTING or self.pivoting.mode is not PivotingMode.GRIPPER_PIVOTING:
            return
        if not self.settling.step(dt, omega_hat):
            self.pivoting.finish()

    def _set_point(self, f_n: float, f_measured: float, dt: float, running: int) -> float:
        """The set-point [N] that makes the pads hold f_n [N] while pivoting.

        Pivoting holds the force at f_nP (3.54), the least that keeps the product from sliding down
        the pads: there the gripper's dead band, which left the pads 25 % under it, is tracked
        out. Slipping avoidance keeps its k_s margin and is sent as it is: measured over the table
        4.1 program (seed 0, before its rest at the hold pose), tracking its noisy command too
        turned the product more (0.076 / 0.072 rad mean slow / fast against 0.068 / 0.060).
        """
        if running != PIVOTING:
            self.tracker.shift = 0.0
            return f_n
        limits = self.config.slipping_avoidance
        return clamp(self.tracker.command(f_n, f_measured, dt), limits.f_min, limits.f_max)
