"""The MuJoCo scene: built from the cell with the products' true physics, the arm kinematic in it,
a held product handed over with its velocity, and a hand and a forearm that knock a stocked
neighbour."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from runner.backends.sim.arm_clearance import SLEEP_MARGIN
from runner.backends.sim.mujoco_model import SLEEP_TOLERANCE, box_inertia
from runner.backends.sim.object_truth import box_size
from runner.backends.sim.scene import Scene
from runner.backends.sim.sim_backend import SimBackend
from runner.config.fixture import BoxFixture
from runner.config.types import Pose

ROOT = Path(__file__).resolve().parents[2]


def standing_on_the_tray(configs, sleep_tolerance=SLEEP_TOLERANCE):
    """P_A standing on the pick tray of the cell for 0.2 s, sleeping below sleep_tolerance [m/s]."""
    cell, product = configs
    backend = SimBackend.from_cell(cell, sleep_tolerance=sleep_tolerance)
    backend.add_product("pa", product, cell.fixture("pick_tray").T_world_top())
    backend.advance(0.2)
    return backend, backend.physics.mj


@pytest.fixture
def on_tray(configs):
    """P_A standing on the pick tray of the cell; the MuJoCo scene built after one tick."""
    return standing_on_the_tray(configs)


def test_the_model_has_the_fixtures_the_products_true_physics_and_every_arm_shape(
    configs, on_tray
) -> None:
    cell, product = configs
    backend, mj = on_tray
    m, b = mj.model, mj.built.product_body["pa"]
    assert m.body_mass[b] == pytest.approx(product.sim.mass)
    assert np.allclose(m.body_ipos[b], product.sim.com)
    principal = np.sort(m.body_inertia[b])
    assert np.allclose(
        principal, np.sort(box_inertia(product.sim.mass, box_size(product.geometry)))
    )
    labels = set(mj.built.geom_label)
    assert {box.name for box in backend.scene.boxes} <= labels and "pa" in labels
    assert m.nmocap == len(backend.physics.arm_shapes.geom.geometryObjects)
    assert {"wsg_palm", "wsg_fingertip_left"} <= {
        mj.built.geom_label[g] for g in mj.built.arm_geoms
    }


def test_a_product_standing_on_the_tray_rests_and_its_contacts_carry_its_weight(configs) -> None:
    """Awake (a sleeping product's contacts are not solved), the tray carries it."""
    cell, product = configs
    backend, mj = standing_on_the_tray(configs, None)
    T = backend.scene.products["pa"].T_world_object
    assert np.linalg.norm(T[:3, 3] - cell.fixture("pick_tray").T_world_top()[:3, 3]) < 5e-4
    force, torque = mj.wrench_on("pa", mj.touches())
    assert force == pytest.approx([0.0, 0.0, product.sim.mass * 9.81], abs=0.02)
    assert np.linalg.norm(torque) < 2e-3  # the board holds it upright: no net moment about its CoM


def test_a_held_product_is_driven_and_let_go_with_the_velocity_it_had(on_tray) -> None:
    backend, mj = on_tray
    T = backend.scene.products["pa"].T_world_object.copy()
    mj.hold("pa")
    for k in range(1, 11):  # 10 ms ticks: up, then along +x at 0.2 m/s
        target = T.copy()
        target[:3, 3] += [0.002 * max(k - 5, 0), 0.0, 0.01 * min(k, 5)]
        mj.step(0.01, [np.eye(4)] * mj.model.nmocap, target)
        assert mj.T_world_object("pa") == pytest.approx(target, abs=1e-9)  # where the pads hold it
    mj.hold(None)
    v, w = mj.velocity("pa")
    assert v == pytest.approx([0.2, 0.0, 0.0], abs=1e-9) and w == pytest.approx(np.zeros(3))
    mj.step(0.01, [np.eye(4)] * mj.model.nmocap, None)  # free: it flies on, and starts to fall
    x, _, z = mj.T_world_object("pa")[:3, 3] - target[:3, 3]
    assert x == pytest.approx(0.002, abs=1e-4) and z == pytest.approx(
        -0.5 * 9.81 * 0.01**2, rel=0.3
    )


def stocked_beside_the_hand(configs):
    """The home pose, a stand 80 % of the way the grasp frame sweeps when joint 1 turns 0.3 rad, P_A
    stocked on it with its top above the fingertips."""
    cell, product = configs
    backend = SimBackend.from_cell(cell)
    q1 = backend.sim.arm.q.copy()
    q1[0] += 0.3
    g0 = backend.sim.arm.T_world_frame("grasp_frame")[:3, 3]
    g1 = SimBackend.from_cell(cell, q0=q1).sim.arm.T_world_frame("grasp_frame")[:3, 3]
    x, y, z = g0 + 0.8 * (g1 - g0)
    stand = BoxFixture(
        type="box", name="stand", pose=Pose(xyz=[x, y, 0.0]), size=[0.12, 0.12, z - 0.08]
    )
    backend.scene = Scene([stand], [])
    T = np.eye(4)
    T[:3, 3] = [x, y, z - 0.08]
    backend.add_product("stock", product, T)
    return backend, q1, T


def test_the_arm_sweeping_past_knocks_a_stocked_neighbour_and_the_events_name_the_bodies(
    configs,
) -> None:
    backend, q1, T_start = stocked_beside_the_hand(configs)
    backend.advance(0.5)
    assert backend.events() == []  # standing still, untouched
    backend.command_joint_positions(q1)
    backend.advance(2.5)
    moved = backend.scene.products["stock"].T_world_object[:3, 3] - T_start[:3, 3]
    assert np.hypot(moved[0], moved[1]) > 0.01  # it moved, knocked by the arm
    knocks = [e for e in backend.events() if e.kind == "contact"]
    assert knocks and all(e.cause == "arm" and e.data["bodies"][0] == "stock" for e in knocks)
    assert knocks[0].data["bodies"][1].startswith("wsg_")  # a link of the hand's URDF
    push = next(e for e in backend.events() if e.kind == "push")
    assert push.data["product"] == "stock" and push.data["by"] == knocks[0].data["bodies"][1]
    assert push.data["moved"] == pytest.approx(float(np.hypot(moved[0], moved[1])), abs=1e-3)


def stocked_beside_the_forearm(configs, turn: float = 1.0, at: float = 0.6):
    """The home pose and P_A stocked on a thin pole, centred on the arm's link-4 shape where joint 1
    turned by `at` [rad] puts it: turning joint 1 by `turn` [rad] sweeps the forearm through it,
    far above the hand (which passes half a metre out and 0.2 m lower)."""
    cell, product = configs
    backend = SimBackend.from_cell(cell)
    q1 = backend.sim.arm.q.copy()
    q1[0] += turn
    link = backend.sim.arm.T_world_frame("iiwa_link_4")[:3, 3]
    radius, height = 0.23, link[2] - 0.07  # the shape's middle; P_A is 0.14 m tall
    x, y = radius * np.cos(at), radius * np.sin(at)
    pole = BoxFixture(
        type="box", name="pole", pose=Pose(xyz=[x, y, 0.0]), size=[0.04, 0.04, height]
    )
    backend.scene = Scene([pole], [])
    T = np.eye(4)
    T[:3, :3] = [[np.cos(at), -np.sin(at), 0.0], [np.sin(at), np.cos(at), 0.0], [0.0, 0.0, 1.0]]
    T[:3, 3] = [x, y, height]
    backend.add_product("stock", product, T)
    return backend, q1, T


def test_the_forearm_sweeping_past_knocks_a_stocked_neighbour_off_its_pole(configs) -> None:
    backend, q1, T_start = stocked_beside_the_forearm(configs)
    backend.advance(0.5)
    assert backend.events() == []  # standing still on its pole, untouched
    backend.command_joint_positions(q1)
    backend.advance(2.5)
    moved = backend.scene.products["stock"].T_world_object[:3, 3] - T_start[:3, 3]
    assert np.linalg.norm(moved) > 0.05  # knocked off the pole: it fell
    knocks = [
        e.data["bodies"]
        for e in backend.events()
        if e.kind == "contact" and e.cause == "arm" and "stock" in e.data["bodies"]
    ]
    links = {body for pair in knocks for body in pair if body != "stock"}
    assert links and all(link.startswith("iiwa_link_") for link in links), links
    push = next(e for e in backend.events() if e.kind == "push")
    assert push.data["product"] == "stock" and push.data["by"] in links and push.data["tipped"]


SLEEP_ERROR = 1e-4  # a product put to sleep rests this close [m] to where it would rest awake


def released_onto_the_tray(configs, sleep_tolerance):
    """P_A let go of 1 cm above the pick tray, sliding at 5 cm/s and spinning; 1 s later."""
    cell, product = configs
    backend = SimBackend.from_cell(cell, sleep_tolerance=sleep_tolerance)
    T = cell.fixture("pick_tray").T_world_top().copy()
    T[2, 3] += 0.01
    backend.release_product("pa", product, T, (0.05, 0.0, 0.0), (0.0, 0.0, 0.3))
    backend.advance(0.5)
    return backend


def test_a_product_at_rest_far_from_the_arm_sleeps_within_0_1_mm_of_where_it_rests_awake(
    configs,
) -> None:
    asleep, awake = (released_onto_the_tray(configs, tol) for tol in (SLEEP_TOLERANCE, None))
    mj = asleep.physics.mj
    assert mj.asleep() == {"pa"} and awake.physics.mj.asleep() == frozenset()
    T_sleep, T_awake = (b.scene.products["pa"].T_world_object for b in (asleep, awake))
    assert np.linalg.norm(T_sleep[:3, 3] - T_awake[:3, 3]) < SLEEP_ERROR
    assert np.abs(T_sleep[:3, :3] - T_awake[:3, :3]).max() < SLEEP_ERROR
    assert [(e.time, e.kind, e.data["support"]) for e in asleep.events()] == [
        (e.time, e.kind, e.data["support"]) for e in awake.events()
    ]
    clock, T = mj.data.time, T_sleep.copy()
    asleep.advance(0.5)  # nothing comes near: MuJoCo's steps are skipped, it stays put
    assert mj.data.time == clock and mj.data.ncon == 0 and mj.touches() == []
    assert np.array_equal(asleep.scene.products["pa"].T_world_object, T)


def test_a_sleeping_product_the_forearm_sweeps_into_wakes_and_falls_as_it_would_awake(
    configs,
) -> None:
    """P_A on its pole out of the forearm's reach sleeps, is knocked off as if it never slept."""
    runs = []
    for tolerance in (SLEEP_TOLERANCE, None):
        backend, q1, _ = stocked_beside_the_forearm(configs, turn=1.6, at=1.2)
        backend.physics.sleep_tolerance = tolerance  # the MuJoCo scene is built on the first tick
        backend.advance(0.5)
        runs.append(backend.physics.mj.asleep())
        backend.command_joint_positions(q1)
        backend.advance(2.5)
        runs.append(backend)
    slept, asleep, never, awake = runs
    assert slept == {"stock"} and never == frozenset()
    p_asleep, p_awake = (b.scene.products["stock"].T_world_object[:3, 3] for b in (asleep, awake))
    assert p_asleep[2] < 0.05 and np.linalg.norm(p_asleep - p_awake) < SLEEP_ERROR  # on the floor
    pushes = [[(e.time, e.cause) for e in b.events() if e.kind == "push"] for b in (asleep, awake)]
    assert pushes[0] == pushes[1] == [(pushes[1][0][0], "tipped")]


def test_a_skipped_tick_puts_the_shapes_where_its_last_step_would_have_bit_for_bit(
    on_tray,
) -> None:
    _, mj = on_tray
    rng = np.random.default_rng(7)
    s = mj._shares(5)
    for _ in range(50):
        T1 = np.tile(np.eye(4), (mj.model.nmocap, 1, 1))
        T1[:, :3, 3] = mj.data.mocap_pos + rng.normal(0.0, 0.01, (mj.model.nmocap, 3))
        quat1 = mj.data.mocap_quat + rng.normal(0.0, 0.3, mj.data.mocap_quat.shape)
        quat1 /= np.linalg.norm(quat1, axis=1, keepdims=True)
        every, last = mj._shape_path(T1, quat1, s), mj._shape_path(T1, quat1, s[-1:])
        assert all(np.array_equal(a[-1], b[0]) for a, b in zip(every, last))
        mj.data.mocap_pos[:], mj.data.mocap_quat[:] = every[0][-1], every[1][-1]


def test_a_product_an_arm_shape_comes_within_the_sleep_margin_of_is_kept_awake(on_tray) -> None:
    """Within SLEEP_MARGIN of its box (the shape's bounding sphere): kept awake; 1 mm beyond: not."""
    _, mj = on_tray
    reach, b = mj._clearance, mj.built.product_body["pa"]
    assert reach.margin[0, 0] == SLEEP_MARGIN + mj.model.geom_margin[reach.product_geoms[0]]
    g = int(reach.product_geoms[0])
    x_axis = mj.data.geom_xmat[g].reshape(3, 3)[:, 0]
    far = np.full((mj.model.nmocap, 3), 50.0)
    for extra, near in ((-1e-3, True), (1e-3, False)):
        shapes = far.copy()
        d = reach.box_half[0, 0] + reach.arm[0] + reach.margin[0, 0] + extra
        shapes[0] = mj.data.geom_xpos[g] + d * x_axis
        assert mj._wake_near(shapes, shapes) is near
        assert np.signbit(mj.data.xfrc_applied[b, 0]) == near  # -0.0: MuJoCo wakes it
        assert mj._wake_near(shapes - 2e-3 * x_axis, shapes)  # from 2 mm closer: near on the way


def test_no_shape_centre_moves_farther_than_the_levers_bound(configs) -> None:
    """hand_geometry.levers bounds every shape centre's motion between two joint positions."""
    cell, _ = configs
    backend = SimBackend.from_cell(cell)
    shapes, arm = backend.physics.arm_shapes, backend.sim.arm
    model, rng = shapes.model, np.random.default_rng(3)
    lo, hi = model.lowerPositionLimit, model.upperPositionLimit
    for scale in (1e-3, 0.05, 1.0):
        for _ in range(100):
            q_a = rng.uniform(lo, hi)
            q_b = np.clip(q_a + scale * rng.normal(size=q_a.shape) * (hi - lo), lo, hi)
            p_a, p_b = (shapes.poses(q, arm.params.T_world_base)[:, :3, 3] for q in (q_a, q_b))
            bound = np.abs(q_b - q_a) @ shapes.levers
            assert np.linalg.norm(p_b - p_a, axis=1).max() <= bound


def swept_into(configs, exact: bool):
    """The forearm sweeping into P_A asleep on its pole; exact: every tick runs the near test, puts
    the shapes where it goes at once and watches the contacts in full (the tick by tick path the
    clearance bound, the deferral and the calm watch spare).
    Returns the backend and, per tick, (skipped, T_world_object, mocap_pos, mocap_quat)."""
    backend, q1, _ = stocked_beside_the_forearm(configs, turn=1.6, at=1.2)
    ticks = []
    for duration, q in ((0.5, None), (2.5, q1)):
        if q is not None:
            backend.command_joint_positions(q)
        for _ in range(round(duration / 0.01)):
            backend.advance(0.01)
            mj = backend.physics.mj
            if exact:
                mj._clear.reset()
                mj.settle_shapes()
                backend.physics.watch._calm = None  # the next update takes the whole path
            T = backend.scene.products["stock"].T_world_object.copy()
            ticks.append((mj._skipped, T, mj.data.mocap_pos.copy(), mj.data.mocap_quat.copy()))
    return backend, ticks


def test_the_clearance_bound_deferred_shapes_and_calm_watch_change_no_number(configs) -> None:
    """Skipping the near test while the joint motion cannot have closed the gap, the mocap poses
    of skipped ticks until a step, and the contact watch of ticks where nothing can happen: the
    same ticks skip, the same poses bit for bit (the mocap quats up to sign: the same rotations),
    the same events and the same contact times seen."""
    (lazy, fast), (eager, slow) = (swept_into(configs, exact) for exact in (False, True))
    assert sum(t[0] for t in fast) > 10 and not all(t[0] for t in fast)
    for (skip_a, T_a, pos_a, quat_a), (skip_b, T_b, pos_b, quat_b) in zip(fast, slow):
        assert skip_a == skip_b and np.array_equal(T_a, T_b)
        if not skip_a:  # a step settled the shapes in both
            assert np.array_equal(pos_a, pos_b)
            same = [np.array_equal(a, b) or np.array_equal(a, -b) for a, b in zip(quat_a, quat_b)]
            assert all(same)
    assert lazy.events() == eager.events()
    watches = [b.physics.watch for b in (lazy, eager)]
    for watch in watches:
        watch._settle_quiet()
    assert watches[0]._seen == watches[1]._seen and watches[0]._seen


def test_the_poses_kept_while_a_qpos_is_unchanged_are_the_ones_formed_afresh(configs) -> None:
    """T_world_objects hands out a copy of its last pose of a product whose qpos did not change:
    bit for bit what T_world_object forms from MuJoCo's state, tick after tick."""
    backend = released_onto_the_tray(configs, SLEEP_TOLERANCE)
    mj = backend.physics.mj
    for _ in range(30):
        backend.advance(0.01)
        poses = mj.T_world_objects()
        assert all(np.array_equal(T, mj.T_world_object(n)) for n, T in poses.items())
        assert all(T is not mj.T_world_objects()[n] for n, T in poses.items())
