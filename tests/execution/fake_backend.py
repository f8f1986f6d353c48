"""A kinematic backend for the tests, written against the contract (runner.api) and not the simulator.

Perfect joint tracking; a gripper whose width follows velocity commands and which, given a force
set-point, closes until the pads meet the product and then squeezes with exactly that force;
tactile wrenches from a trivial model of the held product (the squeeze, and each pad carrying
half the weight); a depth camera that ray-casts the products' boxes (no texture, no noise, no
fixtures: the inspection ignores points on fixtures anyway); a scene of products the runner stages
(a `SceneBackend`), picked when the pads close on one, placed where the hand lets go, reported
as "pick" and "place" events. It records its lifecycle calls in `calls`, and can be told to go
into a fault at a given time.
"""

from __future__ import annotations

import numpy as np

from runner.api.observations import (
    FINGERS,
    BackendEvent,
    BackendFault,
    FingerWrench,
    GripperState,
    Intrinsics,
    JointState,
    RGBDImage,
)
from runner.robot import Robot

GRAVITY = np.array([0.0, 0.0, -9.81])  # [m/s^2]
REACH = 0.01  # the grasp origin within a product's box grown by this is between the pads [m]
ON_FACING = 0.02  # a product this close to a facing's centre is in it [m]


class FakeBackend:
    """The contract's Backend (lifecycle, clock, arm, gripper, fingers, camera, events) and SceneBackend."""

    def __init__(self, cell, seed: int = 0, fault_at: float | None = None) -> None:
        self.cell, self.robot = cell, Robot.from_cell(cell)
        self.joint_names = tuple(f"joint_{i}" for i in range(len(cell.robot.home)))
        self.q = np.asarray(cell.robot.home, float)
        self.v = np.zeros_like(self.q)
        self.t, self.width, self.force, self.speed = 0.0, cell.gripper.max_width, 0.0, 0.0
        self.force_set: float | None = None
        self.products: dict[
            str, tuple[object, np.ndarray]
        ] = {}  # name -> (ObjectConfig, T_world_object)
        self.held: tuple[str, np.ndarray] | None = None  # name, T_grasp_object (4, 4)
        self.calls: list[str] = []
        self.fault_at, self._events = fault_at, []

    # -- lifecycle ------------------------------------------------------------------------
    def connect(self) -> None:
        self.calls.append("connect")

    def close(self) -> None:
        self.calls.append("close")

    def stop(self) -> None:
        self.calls.append("stop")
        self.v[:], self.speed, self.force_set = 0.0, 0.0, None

    def fault(self) -> BackendFault | None:
        if self.fault_at is not None and self.t >= self.fault_at:
            return BackendFault("protective_stop", "the arm hit its safety limits", self.fault_at)
        return None

    # -- clock, arm -----------------------------------------------------------------------
    def time(self) -> float:
        return self.t

    def advance(self, duration: float) -> None:
        self.t += duration
        if self.force_set is None:
            self.width = float(
                np.clip(self.width + self.speed * duration, 0.0, self.cell.gripper.max_width)
            )
            self.force = 0.0
            self._maybe_release()
        else:
            self._squeeze()

    def command_joint_positions(self, q: np.ndarray) -> None:
        q = np.asarray(q, float)
        self.v, self.q = np.zeros_like(q), q.copy()

    def joint_state(self) -> JointState:
        return JointState(self.joint_names, self.q.copy(), self.v.copy(), self.t)

    # -- gripper, fingers -----------------------------------------------------------------
    def command_grasp_force(self, f_n: float) -> None:
        self.force_set = float(f_n)

    def command_gripper_velocity(self, velocity: float) -> None:
        self.force_set, self.speed = None, float(velocity)

    def gripper_state(self) -> GripperState:
        return GripperState(
            self.width, self.force, self.speed if self.force_set is None else 0.0, self.t
        )

    def finger_wrench(self, finger: str) -> FingerWrench:
        """Squeeze along z; each pad carries half the held product's weight (in its own frame)."""
        force = np.array([0.0, 0.0, self.force])
        if self.held is not None and self.force > 0.0:
            product = self.products[self.held[0]][0]
            R_finger_world = (self.T_world_grasp() @ self.T_grasp_finger(finger))[:3, :3].T
            force[:2] += (R_finger_world @ (product.mass * GRAVITY / 2))[:2]
        return FingerWrench(force, np.zeros(3), f"tactile_{finger}", self.t)

    def T_grasp_finger(self, finger: str) -> np.ndarray:
        """Left pad on +z of the grasp frame, right pad on -z facing it (y and z flipped)."""
        sign = 1.0 if finger == FINGERS[0] else -1.0
        return np.array(
            [[1.0, 0, 0, 0], [0, sign, 0, 0], [0, 0, sign, sign * self.width / 2], [0, 0, 0, 1.0]]
        )

    # -- camera, events -------------------------------------------------------------------
    def rgbd(self) -> RGBDImage:
        c = self.cell.camera
        intrinsics = Intrinsics(c.fx, c.fy, c.cx, c.cy, c.width, c.height)
        u, v = np.meshgrid(np.arange(c.width) + 0.5, np.arange(c.height) + 0.5)
        rays = np.stack([(u - c.cx) / c.fx, (v - c.cy) / c.fy, np.ones_like(u)], -1).reshape(-1, 3)
        depth = np.full(len(rays), np.inf)
        T_world_camera = self.T_world_frame(self.cell.robot.camera_frame)
        for name, (product, _) in self.products.items():
            depth = np.minimum(
                depth, _box_depth(T_world_camera, self.T_world_object(name), product, rays)
            )
        depth[~np.isfinite(depth)] = 0.0  # no return
        rgb = np.zeros((c.height, c.width, 3), np.uint8)
        return RGBDImage(
            rgb,
            depth.reshape(c.height, c.width).astype(np.float32),
            intrinsics,
            self.cell.robot.camera_frame,
            self.t,
        )

    def T_world_object(self, name: str) -> np.ndarray:
        """Where a product is now: in the hand while held, else where it was put (4, 4)."""
        if self.held is not None and self.held[0] == name:
            return self.T_world_grasp() @ self.held[1]
        return self.products[name][1]

    def events(self) -> list[BackendEvent]:
        return list(self._events)

    # -- the scene the runner stages --------------------------------------------------------
    def has_product(self, name: str) -> bool:
        return name in self.products

    def add_product(self, name: str, product, T_world_object: np.ndarray) -> None:
        self.products[name] = (product, np.asarray(T_world_object, float))

    def T_world_grasp(self) -> np.ndarray:
        """The grasp frame in the world (4, 4) at the measured joints."""
        return self.T_world_frame(self.cell.robot.grasp_frame)

    def T_world_frame(self, frame: str) -> np.ndarray:
        """A robot frame in the world (4, 4) at the measured joints."""
        return self.cell.robot.base.matrix() @ self.robot.frame_pose(
            self.robot.full_q(self.q), frame
        )

    def _squeeze(self) -> None:
        """Close on the product between the pads (picking it), or on nothing."""
        if self.held is None:
            self._pick()
        self.width = self._thickness() if self.held is not None else 0.0
        self.force = self.force_set if self.held is not None else 0.0

    def _pick(self) -> None:
        T_world_grasp = self.T_world_grasp()
        for name, (product, T_world_object) in self.products.items():
            p = np.linalg.solve(T_world_object, T_world_grasp[:, 3])[
                :3
            ]  # the grasp origin, object frame
            half = np.asarray(product.geometry.size, float) / 2 + REACH
            if np.all(np.abs(p - [0.0, 0.0, half[2] - REACH]) <= half):
                self.held = name, np.linalg.solve(T_world_grasp, T_world_object)
                self._events.append(
                    BackendEvent(self.t, "pick", "fingers_closed", {"product": name})
                )
                return

    def _thickness(self) -> float:
        """The held box's extent along the grasp z axis [m]."""
        product, _ = self.products[self.held[0]]
        size = np.asarray(product.geometry.size, float)
        return float(np.abs(self.held[1][:3, :3].T @ np.array([0.0, 0.0, 1.0])) @ size)

    def _maybe_release(self) -> None:
        if self.held is None or self.width < self._thickness() + 0.001:
            return
        name, T_grasp_object = self.held
        product, _ = self.products[name]
        T_world_object = self.T_world_grasp() @ T_grasp_object
        self.products[name], self.held = (product, T_world_object), None
        self._events.append(
            BackendEvent(self.t, "place", "settled", self._placement(T_world_object))
        )

    def _placement(self, T_world_object: np.ndarray) -> dict:
        """Where the product was let go: upright, tilt [rad], the nearest facing and its offset [m]."""
        slots = {
            f"{s.name}/{layer.name}/{facing}": s.T_world_slot(layer.name, facing)[:3, 3]
            for s in self.cell.shelves()
            for layer in s.layers
            for facing in layer.facings
        }
        facing = min(
            slots, key=lambda name: float(np.linalg.norm(T_world_object[:3, 3] - slots[name]))
        )
        offsets = {facing: float(np.linalg.norm((T_world_object[:3, 3] - slots[facing])[:2]))}
        tilt = float(np.arccos(np.clip(T_world_object[2, 2], -1.0, 1.0)))
        return {
            "state": "upright",
            "upright": True,
            "tilt": tilt,
            "facing": facing,
            "offset": offsets[facing],
            "on_facing": offsets[facing] < ON_FACING,
        }


def _box_depth(
    T_world_camera: np.ndarray, T_world_object: np.ndarray, product, rays: np.ndarray
) -> np.ndarray:
    """Depth [m] along the optical axis where each ray (n, 3), z = 1, first meets the product's box.

    Slab test in the box frame (its centre half a height above the object frame's bottom face).
    """
    size = np.asarray(product.geometry.size, float)
    T_box_camera = np.linalg.solve(T_world_object, T_world_camera)
    origin = T_box_camera[:3, 3] - [0.0, 0.0, size[2] / 2]
    directions = rays @ T_box_camera[:3, :3].T
    with np.errstate(divide="ignore", invalid="ignore"):
        t1 = (-size / 2 - origin) / directions
        t2 = (size / 2 - origin) / directions
    near = np.nanmax(np.minimum(t1, t2), axis=1)
    far = np.nanmin(np.maximum(t1, t2), axis=1)
    return np.where((near <= far) & (near > 0.0), near, np.inf)
