"""One estimation step of the grasp loop: CoR, slip observer and f_nLS from one wrench sample."""

from __future__ import annotations

from typing import NamedTuple

from skills.contact.contact_params import ContactParams
from skills.contact.cor_solver import CorRegion, CorSolverConfig
from skills.contact.grasp_force import f_nls_at
from skills.contact.limit_surface import LimitSurface
from skills.contact.slip_observer import SlipObserver, WrenchMeasurement


class GraspEstimate(NamedTuple):
    """What the grasp controllers read each sample.

    c_tilde [-] CoR (2.80), c_vcor [-] VCoR (2.53), omega_hat [rad/s], g and y [N m],
    f_nls [N] the minimum force (3.47)-(3.48) for one finger, the measured wrench
    (f_t [N], tau_n [N m], f_n [N], one finger's share), and the CoR branch.
    """

    c_tilde: float
    c_vcor: float
    omega_hat: float
    g: float
    y: float
    f_nls: float
    f_t: float
    tau_n: float
    f_n: float
    region: CorRegion


class GraspEstimator:
    """SlipObserver plus f_nLS: step(dt, wrench) -> GraspEstimate, explicit state in the observer."""

    def __init__(
        self,
        params: ContactParams,
        ls: LimitSurface | None = None,
        inertia: float = 1.1e-3,
        sigma0: float = 50.0,
        gain: float = 100.0,
        fingers: int = 1,
        cor_config: CorSolverConfig = CorSolverConfig(),
        g_min: float = 1e-3,
    ) -> None:
        self.params = params
        self.observer = SlipObserver(params, ls, inertia, sigma0, gain, fingers, cor_config, g_min)
        self.ls = self.observer.ls

    def step(self, dt: float, measurement: WrenchMeasurement, substeps: int = 1) -> GraspEstimate:
        """Estimate from one wrench sample dt [s] after the previous one, the observer in `substeps` steps.

        f_nLS depends on the sample and the VCoR only, so it is computed once, after the last substep.
        """
        out = self.observer.step(dt / substeps, measurement)
        for _ in range(substeps - 1):
            out = self.observer.step_again(dt / substeps)
        cor = out.cor
        f_t, tau_n, f_n = float(measurement[0]), float(measurement[1]), float(measurement[2])
        f_nls = (
            0.0
            if cor.region is CorRegion.NO_LOAD
            else f_nls_at(f_t, tau_n, cor.c_vcor, self.params, self.ls)
        )
        return GraspEstimate(
            out.c_tilde, cor.c_vcor, out.omega_hat, out.g, out.y, f_nls, f_t, tau_n, f_n, cor.region
        )
