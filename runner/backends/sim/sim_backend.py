"""`SimBackend`: the embedded simulator behind the `Backend` protocol, built from a cell config.

Deterministic given its seed: every noise stream draws from the simulator's one generator
and the clock advances in whole fixed steps, so a run with the same commands replays exactly.
With a `Scene`, closing the fingers on a product picks it (only
closing: opening fingers never take hold), opening them lets it go (events
"pick", then "place" once it rests; a product that slips out is a "drop" and lands where it
falls). Outside the pads MuJoCo simulates the scene (runner.backends.sim.mujoco_scene): the arm's
shapes knock and push free products, a held one meets boards and neighbours; "contact" and "push"
events name the bodies (runner.backends.sim.scene_events).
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
from runner.backends.sim.hand_geometry import HandGeometry
from runner.backends.sim.in_hand_object import InHandObject
from runner.backends.sim.mujoco_model import SLEEP_TOLERANCE
from runner.backends.sim.object_truth import truth_from_config
from runner.backends.sim.rub_rig import SimRubRig
from runner.backends.sim.scene import Product, Scene
from runner.backends.sim.scene_physics import ScenePhysics
from runner.backends.sim.settling import tilt_of
from runner.backends.sim.simulator import SimParams, Simulator
from runner.backends.sim.tactile_sensor import T_grasp_tactile, TactileParams

SCENE_EVERY = 10  # plant steps between scene updates (100 Hz at 1 ms)
RELEASE_GAP = 0.001  # pads this far beyond the product's thickness have let go [m]


class SimBackend:
    """Arm, gripper, tactile fingers (and, when a camera is attached, RGB-D) of the simulator."""

    def __init__(
        self,
        simulator: Simulator,
        scene: Scene | None = None,
        sleep_tolerance: float | None = SLEEP_TOLERANCE,
    ) -> None:
        """sleep_tolerance [m/s]: products at rest sleep below it (mujoco_model.SLEEP_TOLERANCE;
        None: never, every contact solved every step)."""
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
        arm_shapes = HandGeometry(  # every collision shape of the URDF: MuJoCo's kinematic arm
            simulator.arm.model,
            spec.urdf,
            tuple(f.name for f in simulator.arm.model.frames),
            spec.pad_links,
        )
        # built on the first scene tick
        self.physics = ScenePhysics(self.hand, arm_shapes, sleep_tolerance)

    @staticmethod
    def from_cell(
        cell,
        seed: int = 0,
        q0: np.ndarray | None = None,
        dt: float = 1e-3,
        sleep_tolerance: float | None = SLEEP_TOLERANCE,
    ) -> SimBackend:
        """From a cell config (runner.config.cell.CellConfig); the arm starts at q0 or at home;
        products at rest sleep below sleep_tolerance [m/s] (None: never).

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
        backend = SimBackend(sim, Scene(cell.fixtures, []), sleep_tolerance)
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
        poses = self.physics.arm_poses(self.sim.arm)  # the arm does not move within the tick
        T_world_grasp = poses.T_world_grasp
        self.physics.world(self.scene, self.sim.arm, self.sim.time, self._held_name())
        if self._held is None:
            self._try_pick(T_world_grasp)
        product = self._held
        if product is not None:
            obj = self.sim.object
            if obj.held:
                product.T_world_object = self.scene.held_pose(product, T_world_grasp, obj.pose())
                obj.supported = self.scene.resting(product, product.T_world_object)
            if not obj.held or self.sim.gripper.width > obj.truth.thickness + RELEASE_GAP:
                self._release(product)
        dt = SCENE_EVERY * self.sim.params.dt
        self.sim.events += self.physics.tick(dt, self.scene, self.sim, self._held, poses.shapes)

    def _held_name(self) -> str | None:
        return None if self._held is None else self._held.name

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
        self.physics.mj.hold(product.name)
        self.sim.events.append(
            BackendEvent(self.sim.time, "pick", "fingers_closed", {"product": product.name})
        )

    def _release(self, product: Product) -> None:
        """The fingers let go (or it dropped): MuJoCo takes it over with the velocity it had."""
        product.T_object_grasp = None
        self.sim.detach()
        self._held = None
        self.physics.released(product.name, self.sim.time, tilt_of(product.T_world_object))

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

    def release_product(
        self,
        name: str,
        obj,
        T_world_object: np.ndarray,
        v_world=(0.0, 0.0, 0.0),
        w_world=(0.0,) * 3,
    ) -> Product:
        """A product let go at T_world_object (4, 4) moving with v_world [m/s] and w_world [rad/s]
        (3,) of its origin, world frame: MuJoCo takes it, a "place" event says where it rests."""
        product = self.add_product(name, obj, T_world_object)
        mj = self.physics.world(self.scene, self.sim.arm, self.sim.time, self._held_name())
        mj.set_velocity(name, np.asarray(v_world, float), np.asarray(w_world, float))
        self.physics.watch.released(name, self.sim.time, tilt_of(product.T_world_object))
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
