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
        self.n_elements = n = unit.load.size  # per pad
        # Per unit radius, per pad (n_pads, n): directions (x, y) and e_z x (x, y), area and load.
        self._unit_xy_rot = np.tile(
            np.stack([unit.u_x, unit.u_y, -unit.u_y, unit.u_x])[:, None], (1, n_pads, 1)
        )
        self._unit_area, self._unit_load = (np.tile(a, (n_pads, 1)) for a in (unit.area, unit.load))
        # Per-finger spread [-], (n_pads, n): full, as numpy's same-shape loops cost less than a
        # broadcast's.
        factors = np.asarray(pad.finger_factors(n_pads), dtype=float)
        self._finger = np.repeat(factors, n).reshape(n_pads, n)
        m = n_pads * n
        # Bristle deflections [m], shape (2, M). This and the other per-element state arrays are
        # replaced, never written in place: `pad_wrenches_later` keeps references to them.
        self.z = np.zeros((2, m))
        self._dz = np.zeros((2, m))  # last step's change of z [m]
        self._v, self._v_key = np.zeros((2, m)), ((0.0, 0.0), 0.0)  # last element velocities [m/s]
        self._damping = pad.micro_damping / dt  # sigma1 / (step sigma0) of the last step [-]
        self.f_n = np.zeros(n_pads)  # normal force per pad [N]
        self._set_geometry(np.zeros(n_pads))
        self._set_load(np.zeros(n_pads))

    # -- geometry ---------------------------------------------------------------------------
    def _set_geometry(self, rho: np.ndarray) -> None:
        """Element positions and areas for the pads' contact radii rho [m] (2.24).

        Per pad by broadcasting (n_pads, 1) over (n_pads, n): each element's product is the one a
        repeated (M,) radius gave. The arrays are new (see z); the moments' rows share one.
        """
        self.rho, self.rho_max = rho, max(rho.tolist())  # [m]
        r = rho[:, None]
        m = self.n_pads * self.n_elements
        rows = np.empty((6, m))  # 1, x, y, x^2 + y^2 (the moments of linearise), then e_z x P
        rows[0] = 1.0
        xy_rot = rows[1:3].reshape(2, self.n_pads, -1), rows[4:].reshape(2, self.n_pads, -1)
        np.multiply(self._unit_xy_rot[:2], r, out=xy_rot[0])
        np.multiply(self._unit_xy_rot[2:], r, out=xy_rot[1])
        self.P, self.rot, self._moments = rows[1:3], rows[4:], rows[:4]  # (2, M), (2, M), (4, M)
        np.multiply(self.P[0], self.P[0], out=rows[3])
        rows[3] += self.P[1] * self.P[1]
        area = self._unit_area * (r * r)  # dA [m^2], (n_pads, n)
        sigma0 = self.pad.shear_stiffness * area
        sigma0 *= self._finger
        self._sigma0 = sigma0.reshape(m)  # [N/m]
        self._neg_sigma0 = -self._sigma0  # negated once here, not at every step and sample
        self._neg_sigma0_dt = self._neg_sigma0 * self.dt
        self._beta = (self.beta_A * area).reshape(m)  # [N s/m]
        self._stiffness: dict[int, np.ndarray] = {}  # by step multiple h, see `_stiffness_of`

    def _stiffness_of(self, h: int) -> np.ndarray:
        """sigma0 + sigma1 / (h dt) [N/m], computed on the first step of h after a re-shape."""
        k = self._stiffness.get(h)
        if k is None:
            k = self._stiffness[h] = self._sigma0 * (1.0 + self.pad.micro_damping / (h * self.dt))
        return k

    def _set_load(self, f_n: np.ndarray) -> None:
        """Coulomb limits g_j = mu df_n,j and relaxation rates for normal forces f_n >= 0 [N]."""
        self.f_n = f_n
        self.touching = any(f > 0.0 for f in f_n.tolist())  # a pad carries a normal force
        g = self._unit_load * (self.mu * f_n)[:, None]
        g *= self._finger
        self.g = g.reshape(-1)  # [N]
        self._neg_rate = self._neg_sigma0_dt / np.maximum(self.g, _TINY)  # -relax. per speed [s/m]
        self._neg_rate_2 = None  # twice that, for double steps: computed on the first one

    def set_normal_forces(self, f_n: np.ndarray) -> None:
        """New pad normal forces [N]: bristles beyond the new Coulomb limit micro-slip back to it.

        The radius goes as f_n^gamma, so the patch geometry is re-shaped only once a radius has
        moved by RADIUS_TOLERANCE; the Coulomb limits follow every change.
        """
        f_n = np.maximum(np.asarray(f_n, dtype=float), 0.0)
        rho = self.pad.delta * f_n**self.pad.gamma
        if _reshaped(rho.tolist(), self.rho.tolist()):
            self._set_geometry(rho)
        weaker = any(new < old for new, old in zip(f_n.tolist(), self.f_n.tolist()))
        self._set_load(f_n)
        if weaker:  # only a smaller limit can leave bristles beyond it
            limit = self.g / np.maximum(self._sigma0, _TINY)  # break-away deflection [m]
            size = np.sqrt(np.add.reduce(self.z * self.z, 0))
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

    def _rate(self, h: int) -> np.ndarray:
        """-sigma0 h dt / g [s/m] per element: the relaxation per slip speed over h steps."""
        if h == 1:
            return self._neg_rate
        if h != 2:
            return h * self._neg_rate
        if self._neg_rate_2 is None:
            self._neg_rate_2 = 2 * self._neg_rate
        return self._neg_rate_2

    def linearise(self, v_O: tuple[float, float], omega: float, h: float = 1.0) -> list[float]:
        """Sums of the end-of-step friction f_j = f0_j - D_j v_j' at start velocity (v_O [m/s], omega).

        v_O is the velocity of the object's material point at the pad centre, in the pad plane;
        the step is h * dt. Returns [F0x, F0y, T0, S0, Sx, Sy, S2]: F0 [N], T0 [N m] about the
        pad centre; S* the moments of D [N s/m] with 1, x, y, x^2+y^2 over the elements.
        """
        step = h * self.dt
        damping = self.pad.micro_damping / step  # sigma1 / (h dt) over sigma0 [-]
        stiffness = self._stiffness_of(h)  # sigma0 + sigma1 / (h dt) [N/m]
        v = self._v if (v_O, omega) == self._v_key else self._element_velocity(v_O, omega)
        x_neg = np.hypot(v[0], v[1])
        x_neg *= self._rate(h)  # -sigma0 |v| h dt / g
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
        # w.sum(1) without the method's Python wrapper, negated on the two floats
        sums = [-x for x in np.add.reduce(w, 1).tolist()]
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
