"""Per-element dry friction with elastic stiction over two discretised pads, plus viscous friction.

Every patch element j carries a 2-D bristle deflection z_j obeying the vector LuGre law
    dz_j/dt = v_j - sigma0_j |v_j| / g_j * z_j,      g_j = mu df_n,j,
and pushes on the object with
    f_j = -sigma0_j z_j - sigma1_j dz_j/dt - beta_A dA_j v_j,
where v_j is the object's slip velocity at the element. In steady sliding this is exactly
the Coulomb element of (2.6) plus the viscous element of (2.56), so the limit surface
(2.7), (2.9) and the viscous wrench (2.60)-(2.61) are not coded anywhere: they emerge
from the sum. Below break-away the elements stick elastically; the rim (low pressure)
breaks away first, so break-away, partial slip and stick-slip come out of the same law.
Each pad's sigma0_j and g_j carry that pad's factor of the per-finger spread (PadParams.spread).

Integration (why not explicit): sigma0 is large and the rim's relaxation rate
sigma0 |v| / g grows without bound as the pressure vanishes, so the bristle ODE is
solved exactly over a step for the velocity frozen at the step start, and the object's
velocity is solved linearly-implicitly (`linearise` then `commit`): stable at any step.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from runner.backends.sim.contact_patch import PadParams, unit_patch

_TINY = 1e-12
RADIUS_TOLERANCE = 1e-3  # relative change of a contact radius that re-shapes the patch [-]


def _reshaped(rho: list[float], rho_old: list[float]) -> bool:
    """Has a pad's contact radius [m] moved by RADIUS_TOLERANCE, or a contact appeared or vanished?

    Python floats over the n_pads radii: numpy's dispatch on 2 values costs more than the test,
    and the test runs at every change of the pad force.
    """
    return any(
        abs(r - r0) > RADIUS_TOLERANCE * max(r, _TINY) or (r == 0.0) != (r0 == 0.0)
        for r, r0 in zip(rho, rho_old)
    )


class BristleField:
    """Bristle states of `n_pads` pads centred on the grasp axis, in the pad plane [m]."""

    def __init__(
        self, pad: PadParams, mu: float, beta_A: float, dt: float, n_pads: int = 2
    ) -> None:
        self.pad, self.mu, self.beta_A, self.dt, self.n_pads = pad, mu, beta_A, dt, n_pads
        unit = unit_patch(pad.k, pad.rings)
        self._tiled = tuple(np.tile(a, n_pads) for a in (unit.u_x, unit.u_y, unit.area, unit.load))
        self._unit_xy = np.vstack(self._tiled[:2])  # element directions per unit radius, (2, M)
        self.n_elements = unit.load.size  # per pad
        self._finger = self._per_pad(pad.finger_factors(n_pads))  # per-finger spread [-], (M,)
        m = n_pads * self.n_elements
        # Bristle deflections [m], shape (2, M). This and the other per-element state arrays are
        # replaced, never written in place: `pad_wrenches_later` keeps references to them.
        self.z = np.zeros((2, m))
        self._dz = np.zeros((2, m))  # last step's change of z [m]
        self._v, self._v_key = np.zeros((2, m)), ((0.0, 0.0), 0.0)  # last element velocities [m/s]
        self._damping = pad.micro_damping / dt  # sigma1 / (step sigma0) of the last step [-]
        self.f_n = np.zeros(n_pads)  # normal force per pad [N]
        self.rho = np.zeros(n_pads)  # contact radius per pad [m]
        self._set_geometry(np.zeros(n_pads))
        self._set_load(np.zeros(n_pads))

    # -- geometry ---------------------------------------------------------------------------
    def _per_pad(self, values: np.ndarray) -> np.ndarray:
        return np.repeat(np.asarray(values, dtype=float), self.n_elements)

    def _set_geometry(self, f_n: np.ndarray) -> None:
        """Element positions and areas for the contact radii (2.24) at normal forces f_n [N]."""
        u_area = self._tiled[2]
        self.rho = self.pad.delta * np.maximum(np.asarray(f_n, dtype=float), 0.0) ** self.pad.gamma
        self.rho_max = float(self.rho.max())  # [m]
        rho = self._per_pad(self.rho)
        # Filled in place rather than by np.vstack: the patch is re-shaped whenever the force moves.
        self.P = rho * self._unit_xy  # element positions [m], (2, M)
        self.rot = np.empty_like(self.P)  # e_z x P, (2, M)
        np.negative(self.P[1], out=self.rot[0])
        self.rot[1] = self.P[0]
        area = rho * rho * u_area  # dA [m^2]
        self._sigma0 = self.pad.shear_stiffness * area * self._finger  # [N/m]
        self._neg_sigma0 = -self._sigma0  # negated once here, not at every step and sample
        self._beta = self.beta_A * area  # [N s/m]
        self._stiffness = {
            h: self._sigma0 * (1.0 + self.pad.micro_damping / (h * self.dt)) for h in (1, 2)
        }
        self._moments = np.empty((4, area.size))  # rows 1, x, y, x^2 + y^2, (4, M)
        self._moments[0] = 1.0
        self._moments[1:3] = self.P
        self._moments[3] = (self.P * self.P).sum(0)

    def _set_load(self, f_n: np.ndarray) -> None:
        """Coulomb limits g_j = mu df_n,j and relaxation rates for normal forces f_n [N]."""
        self.f_n = np.maximum(np.asarray(f_n, dtype=float), 0.0)
        self.g = self.mu * self._per_pad(self.f_n) * self._tiled[3] * self._finger  # [N]
        self._neg_rate = (
            self._neg_sigma0 * self.dt / np.maximum(self.g, _TINY)
        )  # -relaxation per speed [s/m]

    def set_normal_forces(self, f_n: np.ndarray) -> None:
        """New pad normal forces [N]: bristles beyond the new Coulomb limit micro-slip back to it.

        The radius goes as f_n^gamma, so the patch geometry is re-shaped only once a radius has
        moved by RADIUS_TOLERANCE; the Coulomb limits follow every change.
        """
        f_n = np.maximum(np.asarray(f_n, dtype=float), 0.0)
        rho = self.pad.delta * f_n**self.pad.gamma
        if _reshaped(rho.tolist(), self.rho.tolist()):
            self._set_geometry(f_n)
        weaker = any(new < old for new, old in zip(f_n.tolist(), self.f_n.tolist()))
        self._set_load(f_n)
        if weaker:  # only a smaller limit can leave bristles beyond it
            limit = self.g / np.maximum(self._sigma0, _TINY)  # break-away deflection [m]
            size = np.sqrt((self.z * self.z).sum(0))
            self.z = self.z * np.minimum(1.0, limit / np.maximum(size, _TINY))

    def release(self) -> None:
        """Contact lost: every bristle relaxes."""
        self.z = np.zeros_like(self.z)
        self._dz = np.zeros_like(self._dz)

    # -- one step ---------------------------------------------------------------------------
    def _element_velocity(self, v_O: tuple[float, float], omega: float) -> np.ndarray:
        v = omega * self.rot
        v[0] += v_O[0]
        v[1] += v_O[1]
        return v  # (2, M) [m/s]

    def linearise(self, v_O: tuple[float, float], omega: float, h: float = 1.0) -> list[float]:
        """Sums of the end-of-step friction f_j = f0_j - D_j v_j' at start velocity (v_O [m/s], omega).

        v_O is the velocity of the object's material point at the pad centre, in the pad plane;
        the step is h * dt. Returns [F0x, F0y, T0, S0, Sx, Sy, S2]: F0 [N], T0 [N m] about the
        pad centre; S* the moments of D [N s/m] with 1, x, y, x^2+y^2 over the elements.
        """
        step = h * self.dt
        damping = self.pad.micro_damping / step  # sigma1 / (h dt) over sigma0 [-]
        stiffness = self._stiffness[h]  # sigma0 + sigma1 / (h dt) [N/m]
        v = self._v if (v_O, omega) == self._v_key else self._element_velocity(v_O, omega)
        x_neg = np.hypot(v[0], v[1])
        x_neg *= self._neg_rate if h == 1 else h * self._neg_rate  # -sigma0 |v| h dt / g
        em1 = np.expm1(x_neg)  # e - 1, e = exp(-sigma0 |v| h dt / g)
        self._em1, self._damping = em1, damping
        phi_dt = np.minimum(x_neg, -_TINY, out=x_neg)
        np.divide(em1, phi_dt, out=phi_dt)
        phi_dt *= step  # (1 - e) / x * h dt, -> h dt sticking
        self._phi_dt = phi_dt
        # f0 = (sigma1/(h dt) - (sigma0 + sigma1/(h dt)) e) z = -(sigma0 + stiffness em1) z
        w = stiffness * em1
        w += self._sigma0
        w = w * self.z
        d = stiffness * phi_dt
        d += self._beta
        sums = (-np.add.reduce(w, 1)).tolist()  # w.sum(1) without the method's Python wrapper
        sums.append(-float(np.vdot(self.rot, w)))
        return sums + (self._moments @ d).tolist()

    def commit(self, v_O: tuple[float, float], omega: float) -> None:
        """Advance the bristles with the end-of-step velocity (v_O [m/s], omega [rad/s])."""
        v = self._element_velocity(v_O, omega)
        self._v, self._v_key = v, (v_O, omega)  # the next step starts from this velocity
        dz = self._em1 * self.z
        dz += self._phi_dt * v
        self._dz = dz
        self.z = self.z + dz  # a new array: a deferred read-out holds the old one

    def drive(self, v_O: tuple[float, float], omega: float) -> None:
        """Advance one step with the object's slip prescribed (kinematic mode, as a rubbing rig does)."""
        self.linearise(v_O, omega)
        self.commit(v_O, omega)

    # -- read-out ---------------------------------------------------------------------------
    def pad_wrenches(self) -> np.ndarray:
        """Friction each pad applied to the object at the end of the last step, (f_x, f_y, tau_z)
        about its centre. Shape (n_pads, 3)."""
        return self.pad_wrenches_later()()

    def pad_wrenches_later(self) -> Callable[[], np.ndarray]:
        """`pad_wrenches` of the present state, computed when called (the state arrays are replaced,
        not written, by later steps): most tactile samples are never read."""
        state = (self.z, self._dz, self._v, self._damping, self._neg_sigma0, self._beta, self.rot)
        return lambda: _pad_wrenches(*state, self.n_pads, self.n_elements)


def _pad_wrenches(
    z, dz, v, damping: float, neg_sigma0, beta, rot, n_pads: int, n_elements: int
) -> np.ndarray:
    """BristleField.pad_wrenches of the state (z, dz, v, ...) of a field. Shape (n_pads, 3)."""
    f = neg_sigma0 * (z + damping * dz) - beta * v  # (2, M)
    # np.add.reduce is what .sum calls (the same sums, without the Python wrapper); the sum
    # over the two rows of (rot * f) is their one addition.
    forces = np.add.reduce(f.reshape(2, n_pads, n_elements), -1)  # (2, n_pads)
    moment = rot * f
    torques = np.add.reduce((moment[0] + moment[1]).reshape(n_pads, n_elements), -1)
    wrenches = np.empty((n_pads, 3))  # filled in place: np.column_stack's dispatch costs more
    wrenches[:, :2] = forces.T
    wrenches[:, 2] = torques
    return wrenches
