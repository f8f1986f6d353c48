"""Closed-loop harness for controller tests: the thesis' own slider model (3.8)-(3.9) as the plant.

Controllers are fed the plant's true omega as omega_hat (an ideal observer), so these loops
test the control laws, not the estimation; the physical plant lives in runner/backends/sim.
"""

from scipy.optimize import brentq

from skills.contact.cor_solver import CorRegion
from skills.contact.grasp_estimator import GraspEstimate
from skills.contact.planar_slider import PlanarSlider, SliderLoad, SliderState
from skills.contact.slider_friction import max_dry_torque, sigma1

PERTURBATION = 1e-9  # [rad/s] per step: leaves the unstable stuck equilibrium (remark 3.2)


class SliderPlant:
    """Slider about a fixed CoR c~ under load torque u; f_nLS is the f_n with g(f_n, c~) = |u|."""

    def __init__(self, params, ls, c_tilde, u, f_t=0.0):
        self.params, self.ls, self.c_tilde, self.u, self.f_t = params, ls, c_tilde, u, f_t
        self.slider = PlanarSlider(1.1e-3, 50.0, SliderState(u / 50.0, 0.0))
        self.theta = 0.0

    def f_nls(self):
        if self.u == 0.0:
            return 0.0
        return brentq(
            lambda f: max_dry_torque(f, self.c_tilde, self.params, self.ls) - abs(self.u), 1e-6, 1e3
        )

    def estimate(self):
        omega = self.slider.state.omega
        return GraspEstimate(
            self.c_tilde,
            self.c_tilde,
            omega,
            0.0,
            0.0,
            self.f_nls(),
            self.f_t,
            0.0,
            0.0,
            CorRegion.INSIDE,
        )

    def step(self, dt, f_n):
        s = self.slider.state
        push = PERTURBATION if self.u >= 0 else -PERTURBATION
        self.slider.state = SliderState(s.zeta, s.omega + push)
        load = SliderLoad(
            self.u,
            max_dry_torque(f_n, self.c_tilde, self.params, self.ls),
            sigma1(f_n, self.c_tilde, self.params),
        )
        self.slider.step(dt, load)
        self.theta += dt * self.slider.state.omega
        return self.slider.state
