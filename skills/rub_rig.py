"""The rubbing rig of appendix B.2: what holds the product still while the fingers translate along it.

The thesis rubs the fingers along a product fixed in place and measures "the robot
translational velocity v_t". A rig has two jobs: `grip` closes the fingers on the fixed
product, `hold` is called on every control tick to keep it fixed. On hardware the product is
clamped, so `hold` does nothing; on the simulator `SimRubRig` is the clamp.
"""

from __future__ import annotations

from typing import Protocol

import numpy as np
import pinocchio as pin

from runner.robot import Robot
from skills.servo.frame_velocity import frame_jacobian


class RubRig(Protocol):
    """Grips the fixed product with f_n [N] per pad; holds it still on every tick."""

    def grip(self, backend, f_n: float) -> None:
        ...

    def hold(self, backend) -> None:
        ...


class SimRubRig:
    """A stiff vise on the simulator's held object: an external wrench keeping it still in the world.

    The simulated object is free between the pads; the vise is the contact `set_external_wrench`
    models (a support, a push), set on every plant step: it cancels gravity and the pads'
    friction of the last step, and drives the object's world velocity to zero within `tau` [s]
    and its drift from where it was gripped back within 1/`k_p` [s]. Needs `backend.advance` in
    single plant steps. Reads the simulator's object state: simulator-only by nature.
    """

    def __init__(self, product, T_object_grasp: np.ndarray, robot: Robot, grasp_frame: str | None = None,
                 R_world_base: np.ndarray | None = None, tau: float = 2e-3, k_p: float = 50.0) -> None:
        self.product, self.T_object_grasp = product, np.asarray(T_object_grasp, float)
        self.robot, self.grasp_frame = robot, robot.grasp_frame if grasp_frame is None else grasp_frame
        self.R_world_base = np.eye(3) if R_world_base is None else np.asarray(R_world_base)
        self.tau, self.k_p = tau, k_p
        self._p0: np.ndarray | None = None  # gripped CoM position in the world [m] (3,)

    def grip(self, backend, f_n: float) -> None:
        """The product between the pads, already gripped with f_n [N] (SimBackend.attach_object)."""
        backend.attach_object(self.product, self.T_object_grasp, f_n=f_n)
        self._p0 = self._com_world(backend)

    def _com_world(self, backend) -> np.ndarray:
        obj, sim = backend.sim.object, backend.sim
        T_world_grasp = sim.arm.T_world_frame(sim.arm.params.spec.grasp_frame)
        return T_world_grasp[:3, :3] @ np.array([obj.c[0], obj.c[1], 0.0]) + T_world_grasp[:3, 3]

    def hold(self, backend) -> None:
        """Set the vise's wrench (f_x, f_y [N], tau_z [N m]) at the CoM, in the grasp frame, for the next step."""
        sim, obj = backend.sim, backend.sim.object
        if obj is None or not obj.held or self._p0 is None:
            return
        R_world_grasp = sim.motion.R_world_grasp
        drift_g = R_world_grasp.T @ (self._com_world(backend) - self._p0)
        v_frame_g = R_world_grasp.T @ self._frame_velocity(backend)
        m, inertia = obj.truth.mass, obj.truth.inertia
        u_target = -v_frame_g[:2] - self.k_p * drift_g[:2]  # in-hand CoM velocity that keeps it still
        load = obj.specific_load(sim.motion)
        pads = obj.pad_wrenches().sum(0)  # (f_x, f_y, tau about the pad centre)
        cx, cy = obj.c
        tau_pads_com = pads[2] - (cx * pads[1] - cy * pads[0])
        f = [m * (u_target[i] - obj.u[i]) / self.tau - m * load[i] - pads[i] for i in range(2)]
        tau = inertia * (-obj.u[2] - self.k_p * obj.theta) / self.tau - tau_pads_com
        obj.set_external_wrench((f[0], f[1], tau))

    def _frame_velocity(self, backend) -> np.ndarray:
        """Linear velocity of the grasp origin in the world [m/s] (3,), from the arm's joint rates."""
        state = backend.joint_state()
        J = frame_jacobian(self.robot, state.position, self.grasp_frame, pin.LOCAL_WORLD_ALIGNED)
        return self.R_world_base @ (J[:3] @ state.velocity)
