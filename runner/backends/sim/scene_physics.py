"""MuJoCo's scene kept in step with the simulator, one 100 Hz scene tick at a time.

Built (runner.backends.sim.mujoco_model) when the staged scene or its products change, stepped
every tick with the arm where the simulator's joint values and finger opening put it and the held
product where the in-hand soft-pad model holds it; the free products take MuJoCo's poses, its
contacts become events (runner.backends.sim.scene_events) and, while a product is held and not
carried by its support, the wrench on it for the in-hand model. A product just let go of does
not touch the arm until the opening pads have left it (the soft-pad model carried that contact).
"""

from __future__ import annotations

import numpy as np

from runner.api.observations import BackendEvent
from runner.backends.sim.arm_clearance import ShapeTargets
from runner.backends.sim.hand_geometry import HandGeometry
from runner.backends.sim.mujoco_model import SLEEP_TOLERANCE, build_scene_model
from runner.backends.sim.mujoco_scene import MujocoScene, Touch
from runner.backends.sim.object_truth import box_size
from runner.backends.sim.scene_events import SceneWatch


class ArmPoses(ShapeTargets):
    """Where the arm puts its collision shapes T_world_shape (S, 4, 4) and its grasp frame
    T_world_grasp (4, 4) at the joint positions q (nq,), from the forward kinematics of `geometry`
    (HandGeometry): each formed when first asked for (a skipped tick may need neither), then kept."""

    def __init__(self, geometry: HandGeometry, arm) -> None:
        super().__init__(None, arm.full_q(), geometry.levers)
        self._geometry, self._T_world_base, self._grasp_id = (
            geometry,
            arm.params.T_world_base,
            arm.grasp_id,
        )
        self._grasp: np.ndarray | None = None

    @property
    def shapes(self) -> np.ndarray:
        """T_world_shape (S, 4, 4) [m]."""
        if self._shapes is None:
            self._shapes = self._geometry.poses(self.q, self._T_world_base)
        return self._shapes

    @property
    def T_world_grasp(self) -> np.ndarray:
        """The grasp frame's pose (4, 4) [m]."""
        if self._grasp is None:
            self._grasp = self._geometry.frame_at(self.q, self._grasp_id, self._T_world_base)
        return self._grasp


def in_grasp(
    force: np.ndarray, torque: np.ndarray, R_world_grasp: np.ndarray
) -> tuple[float, float, float]:
    """A world force [N] and torque [N m] (3,) as the in-hand model's (f_x, f_y, tau_z) in G."""
    f, tau = R_world_grasp.T @ force, R_world_grasp.T @ torque
    return float(f[0]), float(f[1]), float(tau[2])


class ScenePhysics:
    """The MuJoCo scene of a SimBackend: `hand` finds when let-go pads leave a product,
    `arm_shapes` (every collision shape of the URDF) are MuJoCo's kinematic arm; products at rest
    sleep below sleep_tolerance [m/s] (mujoco_model.SLEEP_TOLERANCE; None: never)."""

    def __init__(
        self,
        hand: HandGeometry,
        arm_shapes: HandGeometry,
        sleep_tolerance: float | None = SLEEP_TOLERANCE,
    ) -> None:
        self.hand, self.arm_shapes = hand, arm_shapes
        self.sleep_tolerance = sleep_tolerance
        self.mj: MujocoScene | None = None
        self.watch: SceneWatch | None = None
        self._key: tuple = ()
        self._let_go: str | None = None  # the product just let go of, until the pads leave it

    def world(self, scene, arm, now: float, held: str | None) -> MujocoScene:
        """The MuJoCo scene of `scene` (runner.backends.sim.scene.Scene), rebuilt when it or its
        products changed; arm: runner.backends.sim.arm.Arm; held: the product in the fingers."""
        key = (id(scene), tuple(scene.products))
        if self.mj is None or key != self._key:
            shapes = self.arm_shapes.place(arm.full_q(), arm.params.T_world_base)
            products = list(scene.products.values())
            built = build_scene_model(
                scene.boxes, products, shapes, self.arm_shapes.links, self.sleep_tolerance
            )
            self.mj, self._key = MujocoScene(built), key
            arm_links = frozenset(built.geom_label[g] for g in built.arm_geoms)
            self.watch = SceneWatch(arm_links, frozenset(scene.products), now)
            self.mj.hold(held)
        return self.mj

    def released(self, name: str, now: float, tilt: float) -> None:
        """The fingers let go of `name` at `now` [s], tilted [rad]: MuJoCo takes it over."""
        self.mj.hold(None)
        self._let_go = name
        self.watch.released(name, now, tilt)

    def arm_poses(self, arm) -> ArmPoses:
        """Where arm (runner.backends.sim.arm.Arm) puts its shapes and its grasp frame now, from
        one forward kinematics pass (made when first asked for)."""
        return ArmPoses(self.arm_shapes, arm)

    def tick(self, duration: float, scene, sim, held, shapes: ArmPoses) -> list[BackendEvent]:
        """Step `duration` [s], the arm's shapes moving to `shapes` (arm_poses() of now); sim: runner.backends.sim.simulator.Simulator; held: the Product in the fingers or
        None. Returns the tick's events."""
        arm = sim.arm
        T_held = None if held is None else held.T_world_object
        if self.mj.step(duration, shapes, T_held):  # else every product sleeps where it was
            for name, T in self.mj.T_world_objects(None if held is None else held.name).items():
                scene.products[name].T_world_object = T
        touches = self.mj.touches()
        self._let_go_check(scene, arm)
        name = None if held is None else held.name
        if held is not None:
            self._held_wrench(sim, held.name, touches)
        return self.watch.update(sim.time, touches, scene, self.mj, name)

    def _held_wrench(self, sim, name: str, touches: list[Touch]) -> None:
        """MuJoCo's contacts on the held product for the in-hand model; none while its support
        carries it (the in-hand physics are frozen then)."""
        obj = sim.object
        if obj.supported or not obj.held:
            obj.set_external_wrench((0.0, 0.0, 0.0))
            return
        force, torque = self.mj.wrench_on(name, touches)
        obj.set_external_wrench(in_grasp(force, torque, sim.motion.R_world_grasp))

    def _let_go_check(self, scene, arm) -> None:
        """The product just let go of touches the arm again once the opening pads have left it."""
        if self._let_go is None:
            return
        product = scene.products[self._let_go]
        shapes = self.hand.place(arm.full_q(), arm.params.T_world_base)
        size = box_size(product.config.geometry)
        if not self.hand.contacts(shapes, size, product.T_world_centre()):
            self.mj.set_arm_contact(product.name, True)
            self._let_go = None
