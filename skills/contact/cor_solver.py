"""Inverse LS with viscous friction: the (virtual) CoR c~ of a measured wrench, eq. (2.80).

Sign conventions of Section 2.4: (f_t, tau_n) is the friction wrench on the slider in the
contact frame at the CoP; sign(c~) = -sign(f_t) sign(tau_n), eq. (2.53), and
sign(omega) = -sign(tau_n), eq. (2.47).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import Enum
from typing import NamedTuple

from skills.contact.contact_params import ContactParams
from skills.contact.exceptions import ContactModelError
from skills.contact.limit_surface import LimitSurface, sigma_abs_of_wrench
from skills.contact.safeguarded_newton import safeguarded_newton
from skills.contact.sigma_inverse_table import SigmaInverseTable

_LOG_A_MIN = -60.0  # |c~| = 1e-26: the pure-rotation end of the search in log |c~|


class CorRegion(Enum):
    """Which branch of eq. (2.80) produced c~."""

    INSIDE = "inside"  # sigma-curve, (2.53): the VCoR, independent of f_n
    OUTSIDE = "outside"  # viscous line, (2.78)
    PURE_TRANSLATION = "pure_translation"  # tau_n ~ 0: saturated at +-c_tilde_max
    PURE_ROTATION = "pure_rotation"  # f_t ~ 0: c~ = 0
    NO_LOAD = "no_load"  # f_t ~ 0 and tau_n ~ 0: c~ undefined, previous value held (0 at start)
    NO_NORMAL_FORCE = "no_normal_force"  # f_n ~ 0: only the f_n-free VCoR of (2.53) exists


class CorEstimate(NamedTuple):
    """Normalised CoR c~ = c/rho [-], its branch, the Newton iterations spent, and the VCoR.

    c_vcor is the sigma-curve solution (2.53), which does not depend on f_n; it equals
    c_tilde except on the viscous branch, and is what f_nLS (3.47)-(3.48) needs.
    """

    c_tilde: float
    region: CorRegion
    iterations: int
    c_vcor: float


@dataclass(frozen=True)
class CorSolverConfig:
    """Thresholds and solver limits.

    "tau_n ~ 0" is tied to the contact: |tau_n| <= max(torque_eps, torque_fraction tau_max(f_n))
    with tau_max of eq. (2.32). The author's code used an absolute 1e-3 N m, which at small
    normal forces is a large share of tau_max and saturated finite CoRs (a wrench made at
    c~ = -7 with f_n = 4 N read back as -100). Below torque_fraction = 1e-3 of tau_max the CoR
    lies beyond c_tilde_max anyway (tau~*(100) = 3.6e-3 for k = 4). torque_eps [N m] is a floor
    for the sensor's torque noise (the cell's `tactile.torque_noise`), 0 for noise-free model
    inversion; without f_n (`vcor`) it is the whole threshold. force_eps [N] decides "f_t ~ 0".
    """

    c_tilde_max: float = 100.0
    torque_eps: float = 0.0
    torque_fraction: float = 1e-3
    force_eps: float = 1e-3
    tol: float = 1e-6
    max_iterations: int = 150

    def __post_init__(self) -> None:
        if not self.c_tilde_max > 0.0:
            raise ContactModelError("CorSolverConfig.c_tilde_max must be > 0", self.c_tilde_max)
        if min(self.torque_eps, self.force_eps, self.torque_fraction) < 0.0:
            raise ContactModelError(
                "CorSolverConfig eps and torque_fraction must be >= 0",
                (self.torque_eps, self.force_eps, self.torque_fraction),
            )


def _sign_or_plus(x: float) -> float:
    return -1.0 if x < 0.0 else 1.0


class CorSolver:
    """Warm-started solver of eq. (2.80) for one contact; holds the last c~ (explicit state)."""

    def __init__(
        self,
        params: ContactParams,
        ls: LimitSurface | None = None,
        config: CorSolverConfig = CorSolverConfig(),
    ) -> None:
        self.params = params
        self.ls = ls if ls is not None else LimitSurface(params.k)
        if self.ls.k != params.k:
            raise ContactModelError(
                "LimitSurface k differs from ContactParams.k", (self.ls.k, params.k)
            )
        self.config = config
        self.c_tilde = 0.0  # last estimate, the warm start of the viscous branch
        self._log_sigma_max = self._log_sigma_abs(config.c_tilde_max)
        self._sigma_inverse = SigmaInverseTable(self.ls, params.gamma, config.c_tilde_max)

    def _log_sigma_abs(self, a: float) -> float:
        v = self.ls.star(a)
        return (self.params.gamma + 1.0) * math.log(-v.ft) - math.log(v.tau)

    def _sigma_residual(self, x: float, log_sigma: float) -> tuple[float, float]:
        """ln|sigma|(e^x) - ln|sigma| and its x-derivative; nearly linear in x = ln|c~|."""
        a = math.exp(x)
        v = self.ls.star(a)
        g1 = self.params.gamma + 1.0
        return (
            g1 * math.log(-v.ft) - math.log(v.tau) - log_sigma,
            a * (g1 * v.dft / v.ft - v.dtau / v.tau),
        )

    def _inside(self, f_t: float, tau_n: float) -> tuple[float, int]:
        """|c~| on the sigma-curve, eq. (2.53); c_tilde_max when beyond it."""
        p = self.params
        sigma = sigma_abs_of_wrench(f_t, tau_n, p.mu, p.delta, p.gamma, p.xi_nu)
        if sigma < 1e-300:  # |f_t|^(gamma+1) underflowed: pure rotation to machine precision
            return 0.0, 0
        log_sigma = math.log(sigma)
        if log_sigma >= self._log_sigma_max:
            return self.config.c_tilde_max, 0
        x_hi = math.log(self.config.c_tilde_max)
        x0 = self._sigma_inverse.log_c(log_sigma)  # ~1e-8 off: Newton confirms in one evaluation
        root = safeguarded_newton(
            lambda x: self._sigma_residual(x, log_sigma),
            _LOG_A_MIN,
            x_hi,
            x0,
            self.config.tol,
            self.config.max_iterations,
        )
        return math.exp(root.x), root.iterations

    def _viscous_residual(self, a: float, f_abs: float, t_abs: float) -> tuple[float, float]:
        """|f~*| + 4 xi nu a (|tau~| - tau~*) - |f~|, eq. (2.80) second line, and d/da."""
        v = self.ls.star(a)
        w = 4.0 * self.params.xi_nu
        return (
            -v.ft + w * a * (t_abs - v.tau) - f_abs,
            -v.dft + w * (t_abs - v.tau) - w * a * v.dtau,
        )

    def _outside(self, f_abs: float, t_abs: float, a_start: float) -> tuple[float, int]:
        """|c~| on the viscous line (2.78); unique root, h < 0 left of it, increasing right of it."""
        a_max = self.config.c_tilde_max
        if self._viscous_residual(a_max, f_abs, t_abs)[0] <= 0.0:
            return a_max, 0
        root = safeguarded_newton(
            lambda a: self._viscous_residual(a, f_abs, t_abs),
            0.0,
            a_max,
            a_start,
            self.config.tol * max(a_start, 1e-3),
            self.config.max_iterations,
        )
        return root.x, root.iterations

    def torque_threshold(self, f_n: float | None) -> float:
        """|tau_n| [N m] at or below which tau_n ~ 0 under normal force f_n [N] (None: unknown)."""
        if f_n is None:
            return self.config.torque_eps
        return self._threshold(self.params.tau_max(f_n))

    def _threshold(self, tau_max: float) -> float:
        """torque_threshold of the normal force whose tau_max (2.28) is given [N m]."""
        cfg = self.config
        return max(cfg.torque_eps, cfg.torque_fraction * tau_max)

    def _singular(self, f_t: float, tau_n: float, threshold: float) -> CorEstimate | None:
        """The singular cases of (2.80), tau_n ~ 0 meaning |tau_n| <= threshold [N m]."""
        cfg = self.config
        small_f = abs(f_t) <= cfg.force_eps
        small_tau = abs(tau_n) <= threshold
        if small_f and small_tau:
            return CorEstimate(self.c_tilde, CorRegion.NO_LOAD, 0, self.c_tilde)
        if small_f:
            return CorEstimate(0.0, CorRegion.PURE_ROTATION, 0, 0.0)
        if small_tau:
            # Section 2.4: an arbitrarily small tau_n of the measured sign; +0 counts as positive.
            c = -_sign_or_plus(f_t) * _sign_or_plus(tau_n) * cfg.c_tilde_max
            return CorEstimate(c, CorRegion.PURE_TRANSLATION, 0, c)
        return None

    def _sigma_curve(self, f_t: float, tau_n: float) -> CorEstimate:
        """VCoR on the sigma-curve with the sign constraint of eq. (2.53); saturated is translation."""
        a_in, iterations = self._inside(f_t, tau_n)
        c_in = -_sign_or_plus(f_t) * _sign_or_plus(tau_n) * a_in
        region = CorRegion.PURE_TRANSLATION if a_in >= self.config.c_tilde_max else CorRegion.INSIDE
        return CorEstimate(c_in, region, iterations, c_in)

    def _classify(self, f_t: float, tau_n: float, f_n: float, tau_max: float) -> CorEstimate:
        """The CoR of a wrench off the singular cases under f_n [N], tau_max(f_n) given [N m]."""
        on_curve = self._sigma_curve(f_t, tau_n)
        c_in, iterations = on_curve.c_tilde, on_curve.iterations
        if on_curve.region is CorRegion.PURE_TRANSLATION:
            return on_curve
        a_in, side = abs(c_in), math.copysign(1.0, c_in)
        ft_max = self.params.ft_max(f_n)
        # f_n <= 0, or so small that the normalisation (2.32) under- or overflows:
        if not (
            ft_max > 0.0
            and tau_max > 0.0
            and abs(f_t) < 1e150 * ft_max
            and abs(tau_n) < 1e150 * tau_max
        ):
            return CorEstimate(c_in, CorRegion.NO_NORMAL_FORCE, iterations, c_in)
        f_abs, t_abs = abs(f_t) / ft_max, abs(tau_n) / tau_max
        ft_star, tau_star = self.ls.values(a_in)
        if f_abs * f_abs + t_abs * t_abs < ft_star * ft_star + tau_star * tau_star:  # eq. (2.77)
            return CorEstimate(c_in, CorRegion.INSIDE, iterations, c_in)
        # Warm start from the last estimate when on this side (the bracket keeps it safe).
        previous = self.c_tilde * side
        a_out, more = self._outside(f_abs, t_abs, previous if previous > 0.0 else a_in)
        return CorEstimate(side * a_out, CorRegion.OUTSIDE, iterations + more, c_in)

    def vcor(self, f_t: float, tau_n: float) -> CorEstimate:
        """The f_n-free VCoR of the sigma-curve, eq. (2.53) with the singular cases of (2.80)."""
        if not (math.isfinite(f_t) and math.isfinite(tau_n)):
            raise ContactModelError("vcor needs finite (f_t, tau_n)", (f_t, tau_n))
        threshold = self.torque_threshold(None)
        return self._singular(f_t, tau_n, threshold) or self._sigma_curve(float(f_t), float(tau_n))

    def solve(self, f_t: float, tau_n: float, f_n: float) -> CorEstimate:
        """c~ of the friction wrench f_t [N], tau_n [N m] under normal force f_n [N], eq. (2.80)."""
        if not (math.isfinite(f_t) and math.isfinite(tau_n) and math.isfinite(f_n)):
            raise ContactModelError(
                "cor_from_wrench needs finite (f_t, tau_n, f_n)", (f_t, tau_n, f_n)
            )
        f_t, tau_n, f_n = float(f_t), float(tau_n), float(f_n)  # numpy scalars are ~10x slower
        tau_max = self.params.tau_max(f_n)  # once: the threshold and the normalisation need it
        estimate = self._singular(f_t, tau_n, self._threshold(tau_max)) or self._classify(
            f_t, tau_n, f_n, tau_max
        )
        self.c_tilde = estimate.c_tilde
        return estimate


def cor_from_wrench(
    f_t: float,
    tau_n: float,
    f_n: float,
    params: ContactParams,
    ls: LimitSurface | None = None,
    config: CorSolverConfig = CorSolverConfig(),
) -> float:
    """Normalised CoR c~ [-] of a measured friction wrench, eq. (2.80); stateless (no warm start).

    Pass ls (one LimitSurface per k, reused) in loops: building one costs ~0.3 s.
    """
    return CorSolver(params, ls, config).solve(f_t, tau_n, f_n).c_tilde
