"""`SimBackend`: the embedded simulator behind the `Backend` protocol, built from a cell config.

Deterministic given its seed: every noise stream draws from the simulator's one generator
and the clock advances in whole fixed steps, so a run with the same commands replays exactly.
With a `Scene`, closing the fingers on a product picks it (only closing: opening fingers
never take hold), opening them places it (events
"pick", "place"; a product that slips out is a "drop" and then lands where it falls). The hand's
shapes pressing into a free product push it on its board; when they let go of it a "push" event
says how far it moved and where it rests ("pushed", "blocked" at an obstacle, or "tipped").
"""

from __future__ import annotations

import numpy as np

from runner.api.exceptions import BackendError, UnknownFrameError
from runner.api.ground_truth import TrueRest
from runner.api.observations import (
    FINGERS,
    BackendEvent,
    BackendFault,
    FingerWrench,
    GripperState,
    JointState,
    RGBDImage,
)
from runner.backends.sim.arm import Arm, ArmParams
from runner.backends.sim.camera import Camera, CameraParams
from runner.backends.sim.contact_patch import PadParams
from runner.backends.sim.gripper import GripperParams
from runner.backends.sim.hand_geometry import REACH, HandGeometry
from runner.backends.sim.in_hand_object import InHandObject
from runner.backends.sim.object_truth import box_size, truth_from_config
from runner.backends.sim.push_episode import PushEpisode, push_step
from runner.backends.sim.rub_rig import SimRubRig
from runner.backends.sim.scene import Product, Scene
from runner.backends.sim.simulator import SimParams, Simulator
from runner.backends.sim.tactile_sensor import T_grasp_tactile, TactileParams

SCENE_EVERY = 10  # plant steps between scene updates (100 Hz at 1 ms)
RELEASE_GAP = 0.001  # pads this far beyond the product's thickness have let go [m]
# A push ends when the hand has not touched the product for this long [s]: a tick without contact
# mid-stroke (the product tilted or slid a little ahead of the hand) is not a let-go.
PUSH_LET_GO = 0.1


class SimBackend:
    """Arm, gripper, tactile fingers (and, when a camera is attached, RGB-D) of the simulator."""

    def __init__(self, simulator: Simulator, scene: Scene | None = None) -> None:
        if simulator.arm is None:
            raise BackendError("a SimBackend needs a simulator with an arm")
        self.sim = simulator
        self.scene = scene
        self.camera: Camera | None = None  # rgbd() refuses until one is attached
        self._frame: RGBDImage | None = None  # latest rendered frame, replaced at the camera rate
        self._held: Product | None = None
        spec = simulator.arm.params.spec
        self.joint_names: tuple[str, ...] = spec.arm_joints
        self.hand = HandGeometry(simulator.arm.model, spec.urdf, spec.hand_links, spec.pad_links)
        self._pushes: dict[str, PushEpisode] = {}  # free products the hand is in contact with
        self._let_go: str | None = (
            None  # the product just released, until the opening pads leave it
        )

    @staticmethod
    def from_cell(
        cell, seed: int = 0, q0: np.ndarray | None = None, dt: float = 1e-3
    ) -> SimBackend:
        """From a cell config (runner.config.cell.CellConfig); the arm starts at q0 or at home.

        The pads and sensors are the cell's `sim:` truth, never the controller's `pad:`/`tactile:`.
        """
        arm = Arm(ArmParams.from_cell(cell), np.asarray(cell.robot.home if q0 is None else q0))
        sim = Simulator(
            PadParams.from_truth(cell.sim.pad),
            GripperParams.from_config(cell.gripper),
            TactileParams.from_truth(cell.sim.tactile),
            SimParams(dt=dt, seed=seed),
            arm=arm,
            width=cell.gripper.max_width,
        )
        backend = SimBackend(sim, Scene(cell.fixtures, []))
        # Its own stream: looking (or not) at the camera leaves the tactile noise unchanged.
        backend.camera = Camera(CameraParams.from_config(cell.camera), sim.rng.spawn(1)[0])
        return backend

    # -- lifecycle ------------------------------------------------------------------------
    def connect(self) -> None:
        """Nothing to reach: the plant is in this process."""

    def close(self) -> None:
        """Halt; the plant stays inspectable (its scene, its events) after the run."""
        self.stop()

    def stop(self) -> None:
        """Hold the measured arm position and stop the fingers (a force set-point is cancelled)."""
        self.sim.arm.command(self.sim.arm.q.copy())
        self.sim.command_gripper_velocity(0.0)

    def fault(self) -> BackendFault | None:
        """Never: the simulated arm refuses bad commands with a CommandError instead."""
        return None

    # -- clock ----------------------------------------------------------------------------
    def time(self) -> float:
        """Simulated time [s]."""
        return self.sim.time

    def advance(self, duration: float) -> None:
        """Simulate `duration` [s] with the current commands; the scene is updated at 100 Hz."""
        end = self.sim.steps + max(0, round(duration / self.sim.params.dt))
        while self.sim.steps < end:
            self.sim.run_until(min(end, (self.sim.steps // SCENE_EVERY + 1) * SCENE_EVERY))
            if self.scene is not None and self.sim.steps % SCENE_EVERY == 0:
                self._scene_tick()

    def _scene_tick(self) -> None:
        T_world_grasp = self.sim.arm.T_world_frame(self.sim.arm.params.spec.grasp_frame)
        if self._held is None:
            self._try_pick(T_world_grasp)
            if self._held is None:
                self._push(T_world_grasp)
            return
        obj, product = self.sim.object, self._held
        if obj.held:
            product.T_world_object = self.scene.held_pose(product, T_world_grasp, obj.pose())
            obj.supported = self.scene.resting(product, product.T_world_object)
            if self.sim.gripper.width <= obj.truth.thickness + RELEASE_GAP:
                return
        self._release(product)

    def _try_pick(self, T_world_grasp: np.ndarray) -> None:
        """Hold the product the closing pads meet; opening pads take hold of nothing (a product that
        settled after its release, or turned, between them stays where it rests)."""
        gripper = self.sim.gripper
        if gripper.velocity >= 0.0:
            return
        product = self.scene.graspable(T_world_grasp, gripper.width)
        if product is None:
            return
        truth = truth_from_config(product.config, self.scene.pick(product, T_world_grasp))
        gripper.width = max(
            gripper.width, truth.thickness
        )  # the pads meet the faces, not inside them
        obj = self.sim.attach(truth)
        obj.supported = self.scene.resting(product, product.T_world_object)
        self._held = product
        self.sim.events.append(
            BackendEvent(self.sim.time, "pick", "fingers_closed", {"product": product.name})
        )

    def _push(self, T_world_grasp: np.ndarray) -> None:
        """Free products near the hand: pushed where its shapes press into them; an episode ends with an event."""
        near = [
            p
            for p in self.scene.products.values()
            if p.T_object_grasp is None
            and np.linalg.norm(p.T_world_object[:3, 3] - T_world_grasp[:3, 3]) < REACH
        ]
        shapes = None
        for product in near:
            shapes = shapes or self.hand.place(
                self.sim.arm.full_q(), self.sim.arm.params.T_world_base
            )
            contacts = self.hand.contacts(
                shapes, box_size(product.config.geometry), product.T_world_centre()
            )
            if product.name == self._let_go:  # the pads unload as they open: no push
                self._let_go = product.name if contacts else None
            elif contacts:
                self._push_contact(product, contacts)
        for name in [n for n, e in self._pushes.items() if e.last < self.sim.time - PUSH_LET_GO]:
            self._end_push(self._pushes[name], shapes)

    def _push_contact(self, product: Product, contacts: list) -> None:
        episode = self._pushes.setdefault(
            product.name, PushEpisode(product.name, product.T_world_object.copy(), self.sim.time)
        )
        episode.last = self.sim.time
        support, top = self.scene.resting_on(product)
        if support is None or episode.tipped:
            return
        step = push_step(self.scene, product, contacts, top)
        episode.add(step)
        if step.tipped:
            episode.placement = self.scene.topple(product, step.direction)._asdict()

    def _end_push(self, episode: PushEpisode, shapes: list | None) -> None:
        """The hand left the product: a tilted one rocks back, unless that would put it into the hand (it
        then leans on the hand, the episode goes on)."""
        product = self.scene.products[episode.product]
        if episode.placement is None:
            rest = self.scene.let_go_rest(product)
            shapes = shapes or self.hand.place(
                self.sim.arm.full_q(), self.sim.arm.params.T_world_base
            )
            in_hand = self.hand.contacts(
                shapes,
                box_size(product.config.geometry),
                product.T_world_centre(rest.T_world_object),
            )
            if any(c.distance < 0.0 for c in in_hand):
                episode.last = self.sim.time
                return
            episode.placement = self.scene.let_go(product, rest)._asdict()
        del self._pushes[episode.product]
        if episode.force == 0.0:  # touched, never pressed
            return
        placement = episode.placement
        cause = "tipped" if episode.tipped else ("blocked" if episode.blocked_by else "pushed")
        self.sim.events.append(
            BackendEvent(
                self.sim.time,
                "push",
                cause,
                {**placement, **episode.summary(product.T_world_object)},
            )
        )

    def _release(self, product: Product) -> None:
        placement = self.scene.place(product, product.T_world_object)
        self.sim.detach()
        self._held, self._let_go = None, product.name
        cause = "settled" if placement.upright else placement.state
        self.sim.events.append(BackendEvent(self.sim.time, "place", cause, placement._asdict()))

    # -- arm ------------------------------------------------------------------------------
    def command_joint_positions(self, q: np.ndarray) -> None:
        """Joint position set-point [rad], shape (n,)."""
        self.sim.arm.command(q)

    def joint_state(self) -> JointState:
        """Joint positions [rad] and velocities [rad/s]."""
        arm = self.sim.arm
        return JointState(self.joint_names, arm.q.copy(), arm.v.copy(), self.sim.time)

    # -- gripper --------------------------------------------------------------------------
    def command_grasp_force(self, f_n: float) -> None:
        """Squeeze force set-point [N] through the 50 Hz velocity interface."""
        self.sim.command_grasp_force(f_n)

    def command_gripper_velocity(self, velocity: float) -> None:
        """Opening rate [m/s] (> 0 opens)."""
        self.sim.command_gripper_velocity(velocity)

    def gripper_state(self) -> GripperState:
        """Opening [m] and measured grasp force [N]."""
        return self.sim.gripper_state()

    # -- fingers --------------------------------------------------------------------------
    def finger_wrench(self, finger: str) -> FingerWrench:
        """Latest 500 Hz sample of one tactile finger."""
        return self.sim.finger_wrench(finger)

    def T_grasp_finger(self, finger: str) -> np.ndarray:
        """Sensor frame `tactile_<finger>` in the grasp frame. Shape (4, 4)."""
        if finger not in FINGERS:
            raise UnknownFrameError(finger, list(FINGERS))
        return T_grasp_tactile(finger, self.sim.gripper.width)

    # -- camera, events -------------------------------------------------------------------
    def rgbd(self) -> RGBDImage:
        """Latest RGB-D frame of the eye-in-hand camera."""
        if self.camera is None or self.scene is None:
            raise BackendError("this SimBackend has no camera or no scene to render")
        period = 1.0 / self.camera.params.rate
        if self._frame is None or self.sim.time - self._frame.timestamp >= period - 1e-9:
            frame = self.sim.arm.params.spec.camera_frame
            stamp = period * int(
                self.sim.time / period + 1e-9
            )  # frames come at the camera's own clock
            self._frame = self.camera.render(
                self.sim.arm.T_world_frame(frame), self.scene, stamp, frame
            )
        return self._frame

    def events(self) -> list[BackendEvent]:
        """Drops (and other events) so far, oldest first."""
        return list(self.sim.events)

    # -- simulator-only -------------------------------------------------------------------
    def add_product(self, name: str, obj, T_world_object: np.ndarray) -> Product:
        """Put a product (runner.config.object.ObjectConfig) into the scene at T_world_object (4,4)."""
        product = Product(name, obj, np.asarray(T_world_object, dtype=float))
        self.scene.products[name] = product
        return product

    def has_product(self, name: str) -> bool:
        """A product of that name is in the scene."""
        return self.scene is not None and name in self.scene.products

    def rub_rig(self, product, T_object_grasp: np.ndarray) -> SimRubRig:
        """The vise holding `product` (ObjectConfig) in the grasp T_object_grasp (4, 4) for the rub of B.2."""
        return SimRubRig(self, product, T_object_grasp)

    def attach_object(
        self, obj, T_object_grasp: np.ndarray, f_n: float | None = None
    ) -> InHandObject:
        """Put a product between the pads in grasp T_object_grasp, already grasped with f_n [N] if given.

        Outside the scene: nothing picks or places it, it is held until it drops.
        """
        return self.sim.attach(truth_from_config(obj, T_object_grasp), f_n)

    # -- ground truth (runner.api.ground_truth.GroundTruth) --------------------------------
    def true_product_pose(self, name: str) -> np.ndarray:
        """T_world_object (4, 4) [m] of the scene's product `name` (UnknownFrameError: no such)."""
        if self.scene is None or name not in self.scene.products:
            raise UnknownFrameError(name, list(self.scene.products) if self.scene else [])
        return self.scene.products[name].T_world_object.copy()

    def true_rest(self, name: str) -> TrueRest:
        """The product `name` as the scene has it, in the words of its last "place"/"push" event."""
        T_world_object = self.true_product_pose(name)
        rested = [
            e.data
            for e in self.sim.events
            if e.kind in ("place", "push") and e.data.get("product") == name
        ]
        words = rested[-1] if rested else {}
        return TrueRest(
            name,
            T_world_object,
            self.scene.products[name].T_object_grasp is not None,
            words.get("support"),
            words.get("state"),
            words.get("leaning_on"),
        )
