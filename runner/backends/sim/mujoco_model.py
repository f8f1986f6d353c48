"""The MuJoCo model of the cell's scene, built in code (mujoco.MjSpec) from the cell and its products.

Fixtures are static boxes of the world body; each free product is a body with a free joint,
its box (or cylinder) geometry, its true mass and CoM (the object's `sim:` block) and the
inertia of a uniform box about that CoM; each collision primitive of the arm's URDF (links,
fingers, pads) is a mocap body, placed by the simulator's forward kinematics every scene tick.
Contact bits: products touch everything, fixtures and arm shapes touch products only (the arm
does not collide with the cell here: the planner keeps it clear, and a mocap body cannot be
pushed back); a held product stops touching the arm, whose pads the soft-pad model handles.
"""

from __future__ import annotations

from typing import NamedTuple

import coal
import mujoco
import numpy as np

from runner.backends.sim.object_truth import box_size

TIMESTEP = 0.002  # MuJoCo step [s]: 5 per 100 Hz scene tick; stable for 0.1-1 kg boxes on boards
BOARD_FRICTION = 0.3  # cardboard on a painted shelf board (handbook range 0.25-0.4) [-]
HAND_FRICTION = 0.3  # cardboard on the fingers' aluminium housing and pad rims [-]
# Torsional friction [m] (MuJoCo's friction[1]: a length, about mu times the contact patch radius),
# so a product standing on a board resists spinning on the spot; condim 4: sliding + torsional.
TORSIONAL_FRICTION = 0.005
CONDIM = 4
FLOOR = "floor"  # the plane z = 0 under the cell
PRODUCT_BIT, FIXTURE_BIT, ARM_BIT = 1, 2, 4
FREE_AFFINITY = PRODUCT_BIT | FIXTURE_BIT | ARM_BIT  # a free product touches everything
HELD_AFFINITY = PRODUCT_BIT | FIXTURE_BIT  # a held (or just let-go) product: not the arm
# MuJoCo's sleeping islands (mjENBL_SLEEP): a product whose every velocity (angular ones times its
# size, MuJoCo's dof_length) stays below this [m/s] for mjMINAWAKE (10) steps is put to sleep:
# it stands still, with no contacts to solve, until an awake body or an arm shape touches it or
# its state is set. None: no product ever sleeps (every contact solved every step, as before).
SLEEP_TOLERANCE: float | None = 1e-3


class SceneModel(NamedTuple):
    """A compiled scene: model and data; products' body ids by name; for every geom id the name of
    the body it stands for in events (a fixture box, a product, a URDF link); arm geom ids."""

    model: mujoco.MjModel
    data: mujoco.MjData
    product_body: dict[str, int]
    geom_label: tuple[str, ...]
    arm_geoms: frozenset[int]


def quat_of(R: np.ndarray) -> np.ndarray:
    """Unit quaternion (w, x, y, z) of a rotation matrix (3, 3)."""
    q = np.zeros(4)
    mujoco.mju_mat2Quat(q, np.ascontiguousarray(R, dtype=float).reshape(9))
    return q


def box_inertia(mass: float, size: np.ndarray) -> np.ndarray:
    """Principal inertia [kg m^2] (3,) of a uniform box of mass [kg] and full extents size (3,) [m]."""
    s2 = np.asarray(size, float) ** 2
    return mass / 12.0 * (s2.sum() - s2)


def _add_fixture(world, box) -> None:
    """A fixture box (runner.config.fixture.Box) as a static geom of the world body."""
    world.add_geom(
        name=box.name,
        type=mujoco.mjtGeom.mjGEOM_BOX,
        size=np.asarray(box.size, float) / 2.0,
        pos=box.T_world_box[:3, 3],
        quat=quat_of(box.T_world_box[:3, :3]),
        contype=FIXTURE_BIT,
        conaffinity=0,
        friction=[BOARD_FRICTION, TORSIONAL_FRICTION, 0.0],
        priority=1,  # the board's friction, not the product's pad friction, on a board contact
    )


def _add_product(world, product) -> None:
    """A free product (runner.backends.sim.scene.Product): body frame = object frame."""
    config, T = product.config, product.T_world_object
    size = box_size(config.geometry)
    body = world.add_body(name=product.name, pos=T[:3, 3], quat=quat_of(T[:3, :3]))
    body.mass, body.ipos = float(config.sim.mass), np.asarray(config.sim.com, float)
    body.inertia = box_inertia(config.sim.mass, size)
    body.add_freejoint()
    cylinder = config.geometry.type == "cylinder"
    body.add_geom(
        name=product.name,
        type=mujoco.mjtGeom.mjGEOM_CYLINDER if cylinder else mujoco.mjtGeom.mjGEOM_BOX,
        size=[size[0] / 2.0, size[2] / 2.0, 0.0] if cylinder else size / 2.0,
        pos=[0.0, 0.0, size[2] / 2.0],
        contype=PRODUCT_BIT,
        conaffinity=HELD_AFFINITY if product.T_object_grasp is not None else FREE_AFFINITY,
        condim=CONDIM,
        friction=[float(config.sim.mu), TORSIONAL_FRICTION, 0.0],
    )


def _add_arm_shape(world, name: str, shape, T_world_shape: np.ndarray) -> None:
    """A URDF collision primitive (coal Box or Cylinder) as a mocap body at T_world_shape (4, 4)."""
    body = world.add_body(
        name=f"arm:{name}",
        mocap=True,
        pos=T_world_shape[:3, 3],
        quat=quat_of(T_world_shape[:3, :3]),
    )
    if isinstance(shape, coal.Box):
        kind, size = mujoco.mjtGeom.mjGEOM_BOX, np.asarray(shape.halfSide, float)
    else:
        kind, size = mujoco.mjtGeom.mjGEOM_CYLINDER, [shape.radius, shape.halfLength, 0.0]
    body.add_geom(
        type=kind,
        size=size,
        contype=ARM_BIT,
        conaffinity=0,
        friction=[HAND_FRICTION, TORSIONAL_FRICTION, 0.0],
        priority=1,
    )


def build_scene_model(
    boxes: list,
    products: list,
    arm_shapes: list,
    links: dict,
    sleep_tolerance: float | None = SLEEP_TOLERANCE,
) -> SceneModel:
    """Compile the scene: fixture boxes (runner.config.fixture.Box), products (scene.Product) at their
    poses, arm shapes (name, coal shape, T_world_shape) from HandGeometry.place; links: shape name ->
    the URDF link it belongs to (its name in events); products sleep below sleep_tolerance [m/s]
    (None: never)."""
    spec = mujoco.MjSpec()
    spec.modelname = "shelfbot_scene"
    spec.option.timestep = TIMESTEP
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    if sleep_tolerance is not None:
        spec.option.enableflags |= int(mujoco.mjtEnableBit.mjENBL_SLEEP)
        spec.option.sleep_tolerance = sleep_tolerance
    spec.compiler.inertiafromgeom = mujoco.mjtInertiaFromGeom.mjINERTIAFROMGEOM_FALSE
    spec.worldbody.add_geom(  # what a dropped product lands on when no fixture is under it
        name=FLOOR,
        type=mujoco.mjtGeom.mjGEOM_PLANE,
        size=[0.0, 0.0, 1.0],
        contype=FIXTURE_BIT,
        conaffinity=0,
        friction=[BOARD_FRICTION, TORSIONAL_FRICTION, 0.0],
        priority=1,
    )
    for box in boxes:
        _add_fixture(spec.worldbody, box)
    for product in products:
        _add_product(spec.worldbody, product)
    for name, shape, T in arm_shapes:
        _add_arm_shape(spec.worldbody, name, shape, T)
    model = spec.compile()
    return SceneModel(
        model,
        mujoco.MjData(model),
        {p.name: model.body(p.name).id for p in products},
        _labels(model, links),
        frozenset(g for g in range(model.ngeom) if model.geom_contype[g] == ARM_BIT),
    )


def _labels(model: mujoco.MjModel, links: dict) -> tuple[str, ...]:
    """Each geom's name in events: its own (fixtures, products), else its arm body's URDF link."""
    labels = []
    for g in range(model.ngeom):
        name = model.geom(g).name
        body = model.body(int(model.geom_bodyid[g])).name
        labels.append(name or links.get(body.removeprefix("arm:"), body))
    return tuple(labels)
