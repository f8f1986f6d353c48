"""The scene outside the pads, simulated by MuJoCo: one scene tick at a time.

Each tick the arm's shapes (mocap bodies) move from where they were to where the simulated arm
now puts them, interpolated over the MuJoCo steps of the tick; a held product is driven the same
way to the pose the in-hand soft-pad model gives it (its gravity balanced, its velocity the
drive's), so it pushes what it meets, and the wrench MuJoCo's contacts put on it is read back
for the in-hand model. Every other body moves by MuJoCo's physics: a released product keeps the
velocity it had in the fingers, a knocked or shoved one slides, tilts or falls. A product at rest
with no arm shape near (runner.backends.sim.arm_clearance) sleeps; a tick in which all sleep and
none is near skips MuJoCo's steps, which would have moved nothing but the shapes.
"""

from __future__ import annotations

from typing import NamedTuple

import mujoco
import numpy as np

from runner.backends.sim.arm_clearance import ArmClearance, Clearance, ShapeTargets
from runner.backends.sim.exceptions import SimParameterError
from runner.backends.sim.mujoco_model import (
    FREE_AFFINITY,
    HELD_AFFINITY,
    TIMESTEP,
    SceneModel,
    quat_of,
)

GRAVITY = 9.81  # [m/s^2], MuJoCo's default -z gravity


class Touch(NamedTuple):
    """One contact of the last step: the two bodies' names (sorted), normal force [N], the point
    (3,) [m] and the force (3,) [N] on `first` in the world frame."""

    first: str
    second: str
    normal_force: float
    p_world: np.ndarray
    f_world: np.ndarray


def _nlerp(q0: np.ndarray, q1: np.ndarray, s: float) -> np.ndarray:
    """Normalised linear interpolation of unit quaternions (..., 4) by s in [0, 1].

    The ufuncs np.sum and np.linalg.norm run (add.reduce, sqrt of the summed squares) without
    their dispatch, and q1 flipped before the product (a sign flip is exact): the same numbers.
    """
    q1 = np.where(np.add.reduce(q0 * q1, axis=-1, keepdims=True) < 0.0, -q1, q1)
    q = (1.0 - s) * q0 + s * q1
    return q / np.sqrt(np.add.reduce(q * q, axis=-1, keepdims=True))


def quats_of(T: np.ndarray) -> np.ndarray:
    """Unit quaternions (S, 4) (w, x, y, z) of poses (S, 4, 4): mujoco_model.quat_of of each."""
    R = np.ascontiguousarray(T[:, :3, :3]).reshape(-1, 9)
    q = np.zeros((len(R), 4))
    for row, r in zip(q, R):
        mujoco.mju_mat2Quat(row, r)
    return q


_EYE = np.eye(4)  # copied: np.eye's own work costs more than the copy


def pose_matrix(pos: np.ndarray, xmat: np.ndarray) -> np.ndarray:
    """T (4, 4) from a position (3,) and a flat rotation matrix (9,)."""
    T = _EYE.copy()
    T[:3, :3], T[:3, 3] = np.asarray(xmat).reshape(3, 3), pos
    return T


class MujocoScene:
    """The compiled scene (mujoco_model.build_scene_model) and its state between scene ticks."""

    def __init__(self, built: SceneModel) -> None:
        self.built = built
        self.model, self.data = built.model, built.data
        self.held: str | None = None
        self._drive: tuple[np.ndarray, np.ndarray] | None = None  # the held body's (pos, quat)
        self._adr = {
            n: int(self.model.jnt_qposadr[self.model.body_jntadr[b]])
            for n, b in built.product_body.items()
        }
        self._dof = {
            n: int(self.model.jnt_dofadr[self.model.body_jntadr[b]])
            for n, b in built.product_body.items()
        }
        self._tree = {n: int(self.model.body_treeid[b]) for n, b in built.product_body.items()}
        self._share_cache: dict[int, np.ndarray] = {}
        self._poses: dict[str, tuple[bytes, np.ndarray]] = {}  # T_world_objects by qpos bytes
        self._held_state: tuple[np.ndarray, ...] = ()  # the held body's qpos and qvel views
        self._skipped = False  # the last tick skipped MuJoCo's steps: no contact was solved
        self._pending: ShapeTargets | None = None  # where a skipped tick left the shapes
        self._clear = Clearance()  # the gap between the arm and the products while none moves
        self._sleeps = bool(self.model.opt.enableflags & mujoco.mjtEnableBit.mjENBL_SLEEP)
        self._clearance = ArmClearance.of(self.model, built)
        mujoco.mj_forward(self.model, self.data)

    @property
    def products(self) -> tuple[str, ...]:
        """Names of the products it simulates."""
        return tuple(self.built.product_body)

    def _checked(self, name: str) -> str:
        if name not in self.built.product_body:
            raise SimParameterError(f"no product {name!r} in the MuJoCo scene", self.products)
        return name

    def _body(self, name: str) -> int:
        return self.built.product_body[self._checked(name)]

    # -- state ----------------------------------------------------------------------------
    def asleep(self) -> frozenset[str]:
        """The products MuJoCo has put to sleep (mujoco_model.SLEEP_TOLERANCE)."""
        if not self._sleeps or self.data.ntree_awake == self.model.ntree:
            return frozenset()
        tree = self.data.tree_asleep
        return frozenset(n for n, t in self._tree.items() if tree[t] >= 0)

    def T_world_object(self, name: str) -> np.ndarray:
        """Pose of product `name`'s object frame in the world (its free joint's, after the last
        step: MuJoCo's xpos is the step's start). Shape (4, 4)."""
        i, xmat = self._adr[self._checked(name)], np.zeros(9)
        mujoco.mju_quat2Mat(xmat, self.data.qpos[i + 3 : i + 7])
        return pose_matrix(self.data.qpos[i : i + 3], xmat)

    def T_world_objects(self, skip: str | None = None) -> dict[str, np.ndarray]:
        """T_world_object (4, 4) of every product but `skip`, in one pass over MuJoCo's state: the
        numbers T_world_object gives each (a copy of the last ones while its qpos is unchanged,
        as a sleeping product's is)."""
        qpos, xmat, poses = self.data.qpos, np.zeros(9), {}
        for name, i in self._adr.items():
            if name == skip:
                continue
            key = qpos[i : i + 7].tobytes()
            last = self._poses.get(name)
            if last is None or last[0] != key:
                mujoco.mju_quat2Mat(xmat, qpos[i + 3 : i + 7])
                last = self._poses[name] = (key, pose_matrix(qpos[i : i + 3], xmat))
            poses[name] = last[1].copy()
        return poses

    def velocity(self, name: str) -> tuple[np.ndarray, np.ndarray]:
        """Linear velocity of the object origin [m/s] and angular velocity [rad/s], world frame."""
        i = self._dof[self._checked(name)]
        R = self.T_world_object(name)[:3, :3]
        return self.data.qvel[i : i + 3].copy(), R @ self.data.qvel[i + 3 : i + 6]

    def set_velocity(self, name: str, v_world: np.ndarray, w_world: np.ndarray) -> None:
        """Give product `name` the velocity v_world [m/s] of its origin and w_world [rad/s] (3,)."""
        i = self._dof[self._checked(name)]
        R = self.T_world_object(name)[:3, :3]
        self.data.qvel[i : i + 3], self.data.qvel[i + 3 : i + 6] = v_world, R.T @ w_world

    def set_pose(self, name: str, T_world_object: np.ndarray) -> None:
        """Put product `name` at rest at T_world_object (4, 4): a hand that moves it in a test."""
        i, dof, quat = self._adr[self._checked(name)], self._dof[name], np.zeros(4)
        mujoco.mju_mat2Quat(quat, np.ascontiguousarray(T_world_object[:3, :3]).ravel())
        self.data.qpos[i : i + 3], self.data.qpos[i + 3 : i + 7] = T_world_object[:3, 3], quat
        self.data.qvel[dof : dof + 6] = 0.0
        self.settle_shapes()
        self._clear.reset()
        mujoco.mj_forward(self.model, self.data)

    def set_arm_contact(self, name: str, on: bool) -> None:
        """Let product `name` touch the arm's shapes (free) or not (held, or just let go)."""
        geom = int(self.model.body_geomadr[self._body(name)])
        self.model.geom_conaffinity[geom] = FREE_AFFINITY if on else HELD_AFFINITY

    def hold(self, name: str | None) -> None:
        """Drive product `name` from now on (None: let the held one go with its velocity)."""
        if self.held is not None:
            self.data.xfrc_applied[self._body(self.held)] = 0.0
        self.held, self._drive = name, None
        if name is not None:
            b = self._body(name)
            self.set_arm_contact(name, False)
            self.data.xfrc_applied[b, 2] = self.model.body_mass[b] * GRAVITY
            i, j = self._adr[name], self._dof[name]
            self._drive = (self.data.qpos[i : i + 3].copy(), self.data.qpos[i + 3 : i + 7].copy())
            qpos, qvel = self.data.qpos, self.data.qvel  # views of MjData's own buffers
            self._held_state = (
                qpos[i : i + 3],
                qpos[i + 3 : i + 7],
                qvel[j : j + 3],
                qvel[j + 3 : j + 6],
            )

    # -- stepping -------------------------------------------------------------------------
    def step(self, duration: float, arm, T_world_held: np.ndarray | None) -> bool:
        """Run `duration` [s] of MuJoCo steps, the arm's shapes moving to `arm`'s (ShapeTargets, or
        their T_world_shapes (S, 4, 4)) and the held product (if any) to T_world_held (4, 4), both
        linearly over the steps.

        Every step's mocap poses are formed at once (the same numbers as step by step: the same
        element-wise operations), so a step costs MuJoCo's own time and two copies. False when the
        tick skipped MuJoCo's steps (every product asleep, none near a shape: none moved)."""
        n = max(1, round(duration / TIMESTEP))
        arm = arm if isinstance(arm, ShapeTargets) else ShapeTargets(arm)
        drive = self._drive_targets(T_world_held, n * TIMESTEP)
        asleep = drive is None and not self.data.ntree_awake  # every product asleep, none held
        if asleep and self._clear.holds(arm.q):  # no shape can have come near: no test needed
            return self._skip(arm)
        T1 = np.asarray(arm.shapes, float).reshape(-1, 4, 4)
        if not self._wake_near(self._shape_positions(), T1[:, :3, 3]) and asleep:
            self._clear.found(arm.q, arm.levers, self._clearance.slack(self.data, T1[:, :3, 3]))
            return self._skip(arm)
        self._clear.reset()  # the products move
        self.settle_shapes()
        mocap_pos, mocap_quat = self.data.mocap_pos, self.data.mocap_quat  # MjData's own buffers
        positions, quats = self._shape_path(T1, quats_of(T1), self._shares(n))
        held = None if drive is None else self._held_path(drive, np.arange(n) / n)  # (k - 1) / n
        for k in range(n):
            mocap_pos[:] = positions[k]
            mocap_quat[:] = quats[k]
            if held is not None:
                self._drive_held(held, k)
            mujoco.mj_step(self.model, self.data)
        self._skipped = False
        return True

    def _skip(self, arm: ShapeTargets) -> bool:
        """A tick without MuJoCo's steps: the shapes go to `arm`'s when a later tick steps."""
        self._pending, self._skipped = arm, True
        return False

    def _shape_positions(self) -> np.ndarray:
        """Where the shapes are (S, 3) [m]: the last skipped tick's target, else their mocap's (a
        skipped tick's last step puts them at 0 * mocap_pos + target: the same values)."""
        if self._pending is None:
            return self.data.mocap_pos
        return np.asarray(self._pending.shapes, float).reshape(-1, 4, 4)[:, :3, 3]

    def settle_shapes(self) -> None:
        """Put the mocap bodies where the skipped ticks since the last step left them: the numbers
        each skipped tick's last step would have set (the share 1), formed once for the last one.

        Its quats may differ from the tick by tick ones in sign only (each nlerp flips its target
        into the hemisphere of the quat it starts from): the same rotations, bit for bit."""
        if self._pending is None:
            return
        T1 = np.asarray(self._pending.shapes, float).reshape(-1, 4, 4)
        self._pending = None
        positions, quats = self._shape_path(T1, quats_of(T1), self._shares(1))
        self.data.mocap_pos[:], self.data.mocap_quat[:] = positions[0], quats[0]

    def _shape_path(self, T1: np.ndarray, quat1: np.ndarray, s: np.ndarray) -> tuple:
        """The shapes' mocap positions (k, S, 3) and quats (k, S, 4) at the shares s (k, 1, 1) of the
        way from where they are to T1 (S, 4, 4) with quats quat1 (S, 4): each row the same numbers
        whichever other shares are formed with it (element-wise operations)."""
        d = self.data
        return (1.0 - s) * d.mocap_pos + s * T1[:, :3, 3], _nlerp(d.mocap_quat.copy(), quat1, s)

    def _wake_near(self, start: np.ndarray, end: np.ndarray) -> bool:
        """Keep awake each product an arm shape moving from `start` to `end` (S, 3) [m] over the tick
        comes near (arm_clearance.SLEEP_MARGIN). True when there is one, or when products never
        sleep."""
        if not self._sleeps:
            return True
        clearance = self._clearance
        if not len(clearance.product_geoms):
            return False
        near = clearance.near(self.data, start, end)
        # MuJoCo wakes a tree whose applied force is not all zero bytes: -0.0 adds nothing.
        self.data.xfrc_applied[clearance.product_bodies, 0] = np.where(near, -0.0, 0.0)
        return bool(near.any())

    def _shares(self, n: int) -> np.ndarray:
        """k / n for k = 1 .. n, shape (n, 1, 1): formed once per n."""
        s = self._share_cache.get(n)
        if s is None:
            s = self._share_cache[n] = (np.arange(1, n + 1) / n)[:, None, None]
        return s

    def _drive_targets(self, T_world_held: np.ndarray | None, duration: float):
        """(pos0, quat0, pos1, quat1, v_world, w_local) of the held body's motion over the tick."""
        if self.held is None or T_world_held is None or self._drive is None:
            return None
        pos0, quat0 = self._drive
        pos1, quat1 = T_world_held[:3, 3].copy(), quat_of(T_world_held[:3, :3])
        w_local = np.zeros(3)
        mujoco.mju_subQuat(w_local, quat1, quat0)  # rotation from quat0 to quat1, in quat0's frame
        self._drive = (pos1, quat1)
        return pos0, quat0, pos1, quat1, (pos1 - pos0) / duration, w_local / duration

    def _held_path(self, drive: tuple, s: np.ndarray) -> tuple:
        """The held body's (positions (n, 3), quats (n, 4), v, w) at the shares s (n,) of the tick."""
        pos0, quat0, pos1, quat1, v, w = drive
        s = s.reshape(-1, 1)
        return (1.0 - s) * pos0 + s * pos1, _nlerp(quat0, quat1, s), v, w

    def _drive_held(self, path: tuple, k: int) -> None:
        positions, quats, v, w = path
        pos, quat, vel, spin = self._held_state
        pos[:], quat[:], vel[:], spin[:] = positions[k], quats[k], v, w

    # -- contacts -------------------------------------------------------------------------
    def touches(self) -> list[Touch]:
        """The contacts of the last step, one per contact point."""
        m, d, labels = self.model, self.data, self.built.geom_label
        if self._skipped or d.ncon == 0:
            return []
        contact, f6 = d.contact, np.empty((d.ncon, 6))
        for i, row in enumerate(f6):  # each row a contiguous view MuJoCo writes into
            mujoco.mj_contactForce(m, d, i, row)
        forces = np.ascontiguousarray(f6[:, :3])  # the layout einsum was always given
        # rows of each frame: normal (from geom1 to geom2), two tangents; the force on geom2
        f_on_2 = np.einsum("ij,ijk->ik", forces, contact.frame.reshape(-1, 3, 3))
        names = [(labels[g1], labels[g2]) for g1, g2 in contact.geom.tolist()]
        ordered = np.array([a <= b for a, b in names])
        f_first = np.where(ordered[:, None], -f_on_2, f_on_2)  # the force on the sorted first
        return [
            Touch(a, b, f_n, p, f) if a <= b else Touch(b, a, f_n, p, f)
            for (a, b), f_n, p, f in zip(names, forces[:, 0].tolist(), contact.pos.copy(), f_first)
        ]

    def wrench_on(self, name: str, touches: list[Touch]) -> tuple[np.ndarray, np.ndarray]:
        """Contact force [N] and torque about its CoM [N m] on product `name`, world frame (3,) each."""
        com = self.data.xipos[self._body(name)]
        force, torque = np.zeros(3), np.zeros(3)
        for t in touches:
            if name in (t.first, t.second):
                f = t.f_world if t.first == name else -t.f_world
                force += f
                torque += np.cross(t.p_world - com, f)
        return force, torque
