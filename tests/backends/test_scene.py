"""Scene: a product is picked when the fingers close on it, lifted off its support, placed on release."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from runner.backends.sim.object_truth import box_corners, box_size
from runner.backends.sim.scene import Scene
from runner.backends.sim.sim_backend import SimBackend
from runner.config.fixture import BoxFixture
from runner.config.loader import ConfigLoader
from runner.config.types import Pose
from runner.registry import SkillRegistry

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture
def staged():
    """P_A upright on a stand, its 'top' grasp point at the grasp origin of the home pose."""
    loader = ConfigLoader(SkillRegistry())
    cell = loader.load(ROOT / "cells" / "action_cube.yaml", "cell")
    product = loader.load(ROOT / "objects" / "P_A.yaml", "object")
    backend = SimBackend.from_cell(cell)
    T_world_grasp = backend.sim.arm.T_world_frame("grasp_frame")
    T_world_object = np.eye(4)
    T_world_object[:3, 3] = T_world_grasp[:3, 3] - np.array([0.0, 0.0, 0.115])
    x, y, top = (float(v) for v in T_world_object[:3, 3])
    stand = BoxFixture(type="box", name="stand", pose=Pose(xyz=[x, y, 0.0]), size=[0.2, 0.2, top])
    backend.scene = Scene([stand], [])
    backend.add_product("pa", product, T_world_object)
    return backend


def move_elbow(backend: SimBackend, delta: float) -> None:
    q = backend.sim.arm.q_set.copy()
    q[3] += delta
    backend.command_joint_positions(q)
    backend.advance(1.5)


def others(backend: SimBackend) -> list:
    """The events other than "contact", oldest first."""
    return [e for e in backend.events() if e.kind != "contact"]


def test_closing_picks_lifting_frees_lowering_and_opening_places(staged) -> None:
    backend = staged
    backend.command_grasp_force(8.0)
    backend.advance(1.0)
    assert [e.kind for e in backend.events()] == ["pick"]
    assert backend.sim.object.supported  # still on the stand: the stand carries it
    move_elbow(backend, +0.15)  # lifts the hand
    assert not backend.sim.object.supported
    assert backend.scene.products["pa"].T_world_object[2, 3] > 0.03 + 0.252
    move_elbow(backend, -0.15)
    assert backend.sim.object.supported
    backend.command_gripper_velocity(0.05)
    backend.advance(0.5)
    place = others(backend)[-1]
    assert place.kind == "place" and place.cause == "settled"
    assert place.data["support"] == "stand" and place.data["upright"]
    assert backend.sim.object is None


def test_a_held_product_set_on_a_board_is_a_contact_event_naming_both(staged) -> None:
    backend = staged
    backend.command_grasp_force(8.0)
    backend.advance(1.0)
    move_elbow(backend, +0.15)
    touched = len(backend.events())
    lifted = abs(backend.sim.object.pose().theta)  # its true CoM off the hanging line twists it
    move_elbow(backend, -0.15)  # sets it back onto the stand, still held
    contact = next(e for e in backend.events()[touched:] if e.kind == "contact")
    assert contact.cause == "held" and contact.data["bodies"] == ["pa", "stand"]
    assert contact.data["force"] > 0.0
    assert abs(backend.sim.object.pose().theta) < lifted + 1e-3  # the support turns it no further


def test_a_held_product_lowered_onto_a_ledge_under_one_edge_turns_in_the_fingers(staged) -> None:
    """The ledge, 1.5 cm above the stand under P_A's +x edge only, is not its support (nothing under
    its centre): MuJoCo's contact there pushes that edge up, and the wrench, handed to the soft-pad
    model, turns the product in the fingers; set down on the stand alone it does not turn."""
    backend = staged
    backend.command_grasp_force(8.0)
    backend.advance(1.0)
    move_elbow(backend, +0.15)
    stand = backend.scene.fixtures[0]
    x, y, _ = stand.pose.xyz
    ledge = BoxFixture(
        type="box",
        name="ledge",
        pose=Pose(xyz=[x + 0.045, y, 0.0]),
        size=[0.06, 0.2, stand.size[2] + 0.015],
    )
    backend.scene = Scene([stand, ledge], list(backend.scene.products.values()))
    move_elbow(backend, -0.15)
    assert backend.sim.object.held and abs(backend.sim.object.pose().theta) > 0.02
    grazes = [e for e in backend.events() if e.kind == "contact" and "ledge" in e.data["bodies"]]
    assert grazes and grazes[0].cause == "held" and grazes[0].data["bodies"] == ["ledge", "pa"]


def test_a_released_product_in_the_air_falls_and_is_reported(staged) -> None:
    backend = staged
    backend.command_grasp_force(8.0)
    backend.advance(1.0)
    move_elbow(backend, +0.15)
    backend.command_gripper_velocity(0.05)
    backend.advance(1.5)
    assert [e.kind for e in others(backend)] == ["pick", "drop", "place"]
    product = backend.scene.products["pa"]
    stand_top = backend.scene.boxes[0].T_world_box[2, 3] + backend.scene.boxes[0].size[2] / 2
    assert product.corners_world()[:, 2].min() == pytest.approx(stand_top, abs=5e-4)  # on it


@pytest.fixture
def shelf_scene():
    loader = ConfigLoader(SkillRegistry())
    cell = loader.load(ROOT / "cells" / "action_cube.yaml", "cell")
    product = loader.load(ROOT / "objects" / "P_A.yaml", "object")
    return cell, product, SimBackend.from_cell(cell)


def released_at(backend: SimBackend, config, T: np.ndarray, v=(0.0, 0.0, 0.0), w=(0.0, 0.0, 0.0)):
    """P_A let go at T (4, 4) with velocity v [m/s], w [rad/s]; its "place" event's data and it."""
    product = backend.release_product("pa", config, T, v, w)
    backend.advance(3.0)
    place = [e for e in backend.events() if e.kind == "place"]
    assert len(place) == 1, backend.events()
    return place[0].data, product


def test_a_placement_on_its_facing_is_reported_settled(shelf_scene) -> None:
    cell, product_config, backend = shelf_scene
    T_slot = cell.fixture("right_shelf").T_world_slot("middle", "center")
    T = T_slot.copy()
    T[2, 3] += 0.005  # let go 5 mm above the board
    placement, product = released_at(backend, product_config, T)
    assert placement["upright"] and placement["on_facing"]
    assert placement["facing"] == "right_shelf/middle/center"
    assert placement["support"] == "right_shelf/middle"
    assert product.T_world_object[2, 3] == pytest.approx(T_slot[2, 3], abs=2e-4)  # on the board
    assert np.hypot(*(product.T_world_object[:2, 3] - T_slot[:2, 3])) < 5e-4


def tilted_about_y(T: np.ndarray, tilt: float) -> np.ndarray:
    """T turned by `tilt` [rad] about its own y-axis (the planner's place tilt, 4.4.3): + leans the top to +x."""
    R = np.eye(4)
    R[:3, :3] = [[np.cos(tilt), 0, np.sin(tilt)], [0, 1, 0], [-np.sin(tilt), 0, np.cos(tilt)]]
    return T @ R


def on_board(T: np.ndarray, size: np.ndarray, board_z: float) -> np.ndarray:
    """T (4, 4) raised so the box of full extents size (3,) [m] touches z = board_z with its lowest corner."""
    lowest = float((box_corners(size) @ T[:3, :3].T + T[:3, 3])[:, 2].min())
    out = T.copy()
    out[2, 3] += board_z - lowest + 1e-4
    return out


def test_a_placement_off_its_facing_is_reported(shelf_scene) -> None:
    cell, product_config, backend = shelf_scene
    T = cell.fixture("right_shelf").T_world_slot("middle", "center").copy()
    T[:3, 3] += T[:3, 1] * 0.04  # 4 cm sideways
    T[2, 3] += 0.002
    off, _ = released_at(backend, product_config, T)
    assert (
        off["upright"] and not off["on_facing"] and off["offset"] == pytest.approx(0.04, abs=1e-3)
    )


def test_a_box_let_go_slightly_tilted_rocks_back_upright_about_its_lowest_edge(shelf_scene) -> None:
    """P_A tilted 0.25 rad towards the robot: its CoM (0.068 m up) still projects inside the front edge
    (tan 0.25 < 0.025 / 0.068), so gravity turns it back onto its bottom face."""
    cell, product_config, backend = shelf_scene
    T_slot = cell.fixture("right_shelf").T_world_slot("middle", "center")
    T = on_board(tilted_about_y(T_slot, 0.25), box_size(product_config.geometry), T_slot[2, 3])
    placement, product = released_at(backend, product_config, T)
    assert placement["state"] == "upright" and placement["tilt"] < 0.01
    assert placement["release_tilt"] == pytest.approx(0.25)
    assert placement["on_facing"] and placement["offset"] < 0.01
    assert product.corners_world()[:, 2].min() == pytest.approx(T_slot[2, 3], abs=5e-4)


def test_a_box_let_go_tilted_beyond_its_footprint_with_nothing_near_falls_over(shelf_scene) -> None:
    """P_A tilted 0.45 rad towards the open front (tan 0.45 > 0.025 / 0.068): nothing stops it."""
    cell, product_config, backend = shelf_scene
    T_slot = cell.fixture("right_shelf").T_world_slot("middle", "center")
    T = on_board(tilted_about_y(T_slot, 0.45), box_size(product_config.geometry), T_slot[2, 3])
    placement, _ = released_at(backend, product_config, T)
    assert placement["state"] == "fallen" and not placement["on_facing"]
    assert placement["tilt"] == pytest.approx(np.pi / 2, abs=0.02)


def test_a_box_falling_backwards_leans_on_the_back_panel_where_its_top_edge_meets_it(
    shelf_scene,
) -> None:
    """P_A 8 cm from the back panel, let go tilted 0.45 rad towards it: it turns about its back bottom
    edge (d from the panel) until its top back edge, `height` above that edge, touches the panel:
    height sin(tilt) = d."""
    cell, product_config, backend = shelf_scene
    shelf = cell.fixture("right_shelf")
    T_slot = shelf.T_world_slot("middle", "center").copy()
    to_back = 0.08  # back face of the box to the back panel [m]
    x_back_panel = -shelf.size[0] / 2 + 1.5 * shelf.board
    T_slot[:3, 3] += T_slot[:3, 0] * (x_back_panel + to_back + 0.025)
    T = on_board(tilted_about_y(T_slot, -0.45), box_size(product_config.geometry), T_slot[2, 3])
    placement, _ = released_at(backend, product_config, T)
    assert placement["state"] == "leaning" and placement["leaning_on"] == "right_shelf/back"
    half_depth, height = 0.025, 0.14
    d = to_back + half_depth * (1 - np.cos(0.45))  # its back bottom edge that far from the panel
    assert placement["tilt"] == pytest.approx(np.arcsin(d / height), abs=0.03)  # the edge may slide
    assert not placement["upright"]


def test_a_box_falling_sideways_leans_on_its_stocked_neighbour(shelf_scene) -> None:
    """P_A (7 cm wide) let go tilted 0.5 rad sideways, past its footprint (tan 0.5 > 0.032 / 0.068),
    towards a neighbour 8 cm away: it falls about its bottom edge until its top edge, 0.14 m up,
    meets the neighbour, at asin(0.08 / 0.14) = 0.61 rad, and a little more: the bottom edge slides
    out and the shoved neighbour gives way."""
    cell, product_config, backend = shelf_scene
    shelf = cell.fixture("right_shelf")
    T_slot = shelf.T_world_slot("middle", "center")
    T_neighbour = T_slot.copy()
    T_neighbour[:3, 3] += T_slot[:3, 1] * (0.07 + 0.08)  # 8 cm between the two boxes' sides
    backend.add_product("stock", product_config, T_neighbour)
    R = np.eye(4)
    R[:3, :3] = [[1, 0, 0], [0, np.cos(0.5), np.sin(0.5)], [0, -np.sin(0.5), np.cos(0.5)]]
    T = on_board(T_slot @ R, box_size(product_config.geometry), T_slot[2, 3])  # top to +y
    placement, _ = released_at(backend, product_config, T)
    assert placement["state"] == "leaning" and placement["leaning_on"] == "stock"
    assert np.arcsin(0.08 / 0.14) - 0.01 < placement["tilt"] < np.arcsin(0.08 / 0.14) + 0.1
    shoved = [e for e in backend.events() if e.kind == "contact"]
    assert shoved and shoved[0].cause == "products" and shoved[0].data["bodies"] == ["pa", "stock"]


def test_a_release_with_velocity_ends_displaced_and_turned_where_one_at_rest_does_not(
    shelf_scene,
) -> None:
    """The issue's probe: let go 5 mm above the board at 0.1 m/s and 1 rad/s, P_A slides and turns
    before it rests; let go still, it lands where it was."""
    cell, product_config, backend = shelf_scene
    T = cell.fixture("right_shelf").T_world_slot("middle", "center").copy()
    T[2, 3] += 0.005
    moving, product = released_at(backend, product_config, T, (0.1, 0.0, 0.0), (0.0, 0.0, 1.0))
    away = float(np.hypot(*(product.T_world_object[:2, 3] - T[:2, 3])))
    yaw = abs(
        np.arctan2(product.T_world_object[1, 0], product.T_world_object[0, 0])
        - np.arctan2(T[1, 0], T[0, 0])
    )
    assert away > 0.002 and yaw > 0.01 and moving["support"] == "right_shelf/middle"
    still_backend = SimBackend.from_cell(cell)
    _, still = released_at(still_backend, product_config, T)
    assert np.hypot(*(still.T_world_object[:2, 3] - T[:2, 3])) < 5e-4


def test_opening_fingers_never_take_hold_of_a_product_that_turned_between_them(staged) -> None:
    """A released product that settles turned between the opening pads (its width along the grasp
    axis grown to the opening) stays where it rests: only closing pads pick (it was carried off
    the shelf by the next motion, to hang in the camera's view of the next pick)."""
    backend = staged
    backend.command_grasp_force(8.0)
    backend.advance(1.0)
    backend.command_gripper_velocity(0.05)
    backend.advance(0.2)  # "place" once MuJoCo brought it to rest on the stand (opening: 0.077 m)
    assert [e.kind for e in backend.events()] == ["pick", "place"]
    product = backend.scene.products["pa"]
    T_turned = product.T_world_object.copy()
    c, s = np.cos(np.radians(10)), np.sin(np.radians(10))
    T_turned[:3, :3] = T_turned[:3, :3] @ np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    product.T_world_object = T_turned  # 0.07 m wide turned 10 deg: 0.078 m along the grasp axis
    backend.physics.mj.set_pose("pa", T_turned)
    backend.advance(1.0)  # the fingers open on past that, nudging it (MuJoCo: contact, push)
    assert [e.kind for e in backend.events()].count("pick") == 1
    assert backend.sim.object is None and product.T_object_grasp is None
    assert backend.gripper_state().width > 0.08


def test_resting_answers_as_the_support_under_its_centre_says_wherever_the_product(
    staged,
) -> None:
    """resting()'s pre-test (above every box top it could be on) changes no answer: the lowest
    corner against support_under's top, for products placed all over and around the boxes."""
    backend, rng = staged, np.random.default_rng(5)
    scene, product = backend.scene, backend.scene.products["pa"]
    tops = scene._tops
    answers = set()
    for _ in range(400):
        T = np.eye(4)
        T[:3, 3] = rng.uniform(-0.3, 0.3, 3) + backend.scene.products["pa"].T_world_object[:3, 3]
        T[2, 3] = rng.choice(tops) + rng.choice([0.0, 1e-3, 3e-3, rng.uniform(-0.2, 0.2)])
        corners = product.corners_world(T)
        _, top = scene.support_under(T[:3, 3], float(corners[:, 2].max()))
        slow = float(corners[:, 2].min()) - top <= 0.002
        assert scene.resting(product, T) == slow
        answers.add(slow)
    assert answers == {True, False}


def test_the_grasp_frame_alone_is_the_one_placed_with_the_shapes(staged) -> None:
    """HandGeometry.frame_at gives T_world_frame's numbers after poses() at the same q."""
    arm, shapes = staged.sim.arm, staged.physics.arm_shapes
    rng = np.random.default_rng(2)
    for _ in range(20):
        q = rng.uniform(shapes.model.lowerPositionLimit, shapes.model.upperPositionLimit)
        alone = shapes.frame_at(q, arm.grasp_id, arm.params.T_world_base)
        shapes.poses(q, arm.params.T_world_base)
        assert np.array_equal(alone, shapes.T_world_frame(arm.grasp_id, arm.params.T_world_base))
