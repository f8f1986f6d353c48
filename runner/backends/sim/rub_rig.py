"""The simulator's rubbing rig of appendix B.2: a vise holding the product still while the fingers rub.

The thesis rubs the fingers along a product fixed in place. On hardware the product is clamped
and the rig does nothing; on the simulator `SimRubRig` is the clamp. It is what
`SimBackend.rub_rig` gives the calibration skill through the contract (`runner.api.backend.RubRig`).
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin


class SimRubRig:
    """A stiff vise on the simulator's held object: an external wrench keeping it still in the world.

    The simulated object is free between the pads; the vise is the contact `set_external_wrench`
    models (a support, a push), set on every plant step: it cancels gravity and the pads'
    friction of the last step, and drives the object's world velocity to zero within `tau` [s]
    and its drift from where it was gripped back within 1/`k_p` [s], in position and in its angle
    about the grasp axis (a clamp holds the product still in the world, so fingers turning about
    that axis, the torsional rub of B.2 (B.2), rub it too). Needs `backend.advance` in
    single plant steps. Reads the simulator's object state: simulator-only by nature.
    backend: a runner.backends.sim.sim_backend.SimBackend; T_object_grasp (4, 4).
    """

    def __init__(
        self, backend, product, T_object_grasp: np.ndarray, tau: float = 2e-3, k_p: float = 50.0
    ) -> None:
        self.backend, self.product = backend, product
        self.T_object_grasp = np.asarray(T_object_grasp, float)
        self.tau, self.k_p = tau, k_p
        self._p0: np.ndarray | None = None  # gripped CoM position in the world [m] (3,)
        self._R0: np.ndarray | None = None  # R_world_grasp when gripped (3, 3)

    def grip(self, f_n: float) -> None:
        """The product between the pads, already gripped with f_n [N] (SimBackend.attach_object)."""
        self.backend.attach_object(self.product, self.T_object_grasp, f_n=f_n)
        self._p0 = self._com_world()
        self._R0 = self.backend.sim.motion.R_world_grasp.copy()

    def _frame_turn(self) -> float:
        """How far the grasp frame turned about its z axis since the grip [rad]."""
        R = self._R0.T @ self.backend.sim.motion.R_world_grasp
        return float(np.arctan2(R[1, 0], R[0, 0]))

    def _com_world(self) -> np.ndarray:
        sim = self.backend.sim
        T_world_grasp = sim.arm.T_world_frame(sim.arm.params.spec.grasp_frame)
        return (
            T_world_grasp[:3, :3] @ np.array([sim.object.c[0], sim.object.c[1], 0.0])
            + T_world_grasp[:3, 3]
        )

    def hold(self) -> None:
        """Set the vise's wrench (f_x, f_y [N], tau_z [N m]) at the CoM, in the grasp frame, for the next step."""
        sim = self.backend.sim
        obj = sim.object
        if obj is None or not obj.held or self._p0 is None:
            return
        R_world_grasp = sim.motion.R_world_grasp
        drift_g = R_world_grasp.T @ (self._com_world() - self._p0)
        v_frame_g = R_world_grasp.T @ self._frame_velocity()
        m, inertia = obj.truth.mass, obj.truth.inertia
        u_target = (
            -v_frame_g[:2] - self.k_p * drift_g[:2]
        )  # in-hand CoM velocity that keeps it still
        load = obj.specific_load(sim.motion)
        pads = obj.pad_wrenches().sum(0)  # (f_x, f_y, tau about the pad centre)
        cx, cy = obj.c
        tau_pads_com = pads[2] - (cx * pads[1] - cy * pads[0])
        f = [m * (u_target[i] - obj.u[i]) / self.tau - m * load[i] - pads[i] for i in range(2)]
        # In-hand angle theta is relative to the fingers: still in the world is theta = -turn.
        w_frame = float(sim.motion.omega[2])
        world_angle = obj.theta + self._frame_turn()
        tau = inertia * (-w_frame - obj.u[2] - self.k_p * world_angle) / self.tau - tau_pads_com
        obj.set_external_wrench((f[0], f[1], tau))

    def _frame_velocity(self) -> np.ndarray:
        """Linear velocity of the grasp origin in the world [m/s] (3,), from the arm's joint rates."""
        arm = self.backend.sim.arm
        pin.forwardKinematics(arm.model, arm.data, arm.full_q(), arm._full(arm.v, 0.0))
        placement = pin.updateFramePlacement(arm.model, arm.data, arm.grasp_id)
        v_local = pin.getFrameVelocity(arm.model, arm.data, arm.grasp_id, pin.LOCAL).linear
        R_world_base = np.asarray(arm.params.T_world_base)[:3, :3]
        return R_world_base @ placement.rotation @ v_local
