"""Nonlinear slip-velocity observer (3.32)-(3.33), fed by the measured friction wrench."""

from __future__ import annotations

from typing import NamedTuple

from skills.contact.contact_params import ContactParams
from skills.contact.cor_solver import CorEstimate, CorRegion, CorSolver, CorSolverConfig
from skills.contact.exceptions import ContactModelError
from skills.contact.limit_surface import LimitSurface
from skills.contact.planar_slider import SliderLoad, SliderState, integrate_slider
from skills.contact.slider_friction import max_dry_torque, sigma1, slip_output


class WrenchMeasurement(NamedTuple):
    """One contact's friction wrench at the CoP: f_t [N] (contact y), tau_n [N m], f_n [N]."""

    f_t: float
    tau_n: float
    f_n: float


class ObserverOutput(NamedTuple):
    """Per-step estimate: c~ [-], omega_hat [rad/s], zeta_hat [rad], g [N m], y [N m], CoR branch."""

    c_tilde: float
    omega_hat: float
    zeta_hat: float
    g: float
    y: float
    sigma1: float
    cor: CorEstimate


class SlipObserver:
    """Observer (3.32)-(3.33): the slider model with inertia J/(1+l) driven by the measured y.

    With fingers = 2 the measurement is one finger's share of a symmetric grasp
    (GraspWrench.per_finger()) and y, g, sigma_1 are doubled (remark 3.4).
    Defaults: J 1.1e-3 kg m^2, sigma0 50 N m/rad, l 100 (table 3.1, Section 3.4.1);
    g_min [N m] floors g as the author's implementation did (FACTS: 0.001), so that an
    unloaded pad does not make (3.32) infinitely stiff.
    """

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
        if not (inertia > 0.0 and sigma0 > 0.0 and gain >= 0.0 and fingers in (1, 2)):
            raise ContactModelError(
                "SlipObserver needs J > 0, sigma0 > 0, l >= 0, fingers 1 or 2",
                (inertia, sigma0, gain, fingers),
            )
        self.params = params
        self.cor = CorSolver(params, ls, cor_config)
        self.ls = self.cor.ls
        self.inertia, self.sigma0, self.gain, self.fingers = inertia, sigma0, gain, fingers
        self.g_min = g_min
        self.state = SliderState(0.0, 0.0)
        self._last: tuple[WrenchMeasurement, ObserverOutput] | None = None  # see step_again

    def reset(self, state: SliderState = SliderState(0.0, 0.0)) -> None:
        """Restart from a given (zeta_hat, omega_hat)."""
        self.state = state

    def step(self, dt: float, measurement: WrenchMeasurement) -> ObserverOutput:
        """CoR (2.80), then g (3.15), sigma_1 (3.14), y (3.26), then RK4 of (3.32)-(3.33) over dt [s]."""
        # Python floats: numpy scalars would make every scalar operation below ~10x slower.
        f_t, tau_n, f_n = float(measurement[0]), float(measurement[1]), float(measurement[2])
        cor = self.cor.solve(f_t, tau_n, f_n)
        c_tilde = cor.c_tilde
        g = max(max_dry_torque(f_n, c_tilde, self.params, self.ls, self.fingers), self.g_min)
        s1 = sigma1(f_n, c_tilde, self.params, self.fingers)
        y = self.fingers * slip_output(f_t, tau_n, c_tilde, f_n, self.params)
        self._last = (measurement, ObserverOutput(c_tilde, 0.0, 0.0, g, y, s1, cor))
        return self._integrate(dt, self._last[1])

    def step_again(self, dt: float) -> ObserverOutput:
        """step(dt, the last measurement): the next sub-step of one sample.

        The CoR of the same wrench is the same number on every branch but the viscous one, whose
        Newton search starts from the last estimate: only there it is solved again, so the
        outputs are those of step() (bit-identical) at half the cost of a 2-sub-step sample.
        """
        measurement, last = self._last
        if last.cor.region is CorRegion.OUTSIDE:
            return self.step(dt, measurement)
        self.cor.c_tilde = last.c_tilde  # what solve() would leave there
        return self._integrate(dt, last)

    def _integrate(self, dt: float, load: ObserverOutput) -> ObserverOutput:
        """RK4 of (3.32)-(3.33) over dt [s] under the sample's y, g, sigma_1."""
        self.state = integrate_slider(
            self.state,
            dt,
            SliderLoad(load.y, load.g, load.sigma1),
            self.inertia / (1.0 + self.gain),
            self.sigma0,
        )
        zeta, omega = self.state
        return ObserverOutput(load.c_tilde, omega, zeta, load.g, load.y, load.sigma1, load.cor)
