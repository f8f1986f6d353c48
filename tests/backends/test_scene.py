"""Scene: a product is picked when the fingers close on it, lifted off its support, placed on release."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from runner.backends.sim.scene import Product, Scene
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
    place = backend.events()[-1]
    assert place.kind == "place" and place.cause == "settled"
    assert place.data["support"] == "stand" and place.data["upright"]
    assert backend.sim.object is None


def test_a_released_product_in_the_air_falls_and_is_reported(staged) -> None:
    backend = staged
    backend.command_grasp_force(8.0)
    backend.advance(1.0)
    move_elbow(backend, +0.15)
    backend.command_gripper_velocity(0.05)
    backend.advance(0.5)
    kinds = [e.kind for e in backend.events()]
    assert kinds == ["pick", "drop", "place"]
    product = backend.scene.products["pa"]
    stand_top = backend.scene.boxes[0].T_world_box[2, 3] + backend.scene.boxes[0].size[2] / 2
    assert product.corners_world()[:, 2].min() == pytest.approx(stand_top)  # landed on the stand


@pytest.fixture
def shelf_scene():
    loader = ConfigLoader(SkillRegistry())
    cell = loader.load(ROOT / "cells" / "action_cube.yaml", "cell")
    product = loader.load(ROOT / "objects" / "P_A.yaml", "object")
    return cell, product, Scene(cell.fixtures, [])


def released_at(scene: Scene, product_config, T_world_object: np.ndarray):
    product = Product("pa", product_config, T_world_object)
    scene.products["pa"] = product
    return scene.place(product, T_world_object), product


def test_a_placement_on_its_facing_is_reported_settled(shelf_scene) -> None:
    cell, product_config, scene = shelf_scene
    T_slot = cell.fixture("right_shelf").T_world_slot("middle", "center")
    T = T_slot.copy()
    T[2, 3] += 0.005  # let go 5 mm above the board
    placement, product = released_at(scene, product_config, T)
    assert placement.upright and placement.on_facing
    assert placement.facing == "right_shelf/middle/center"
    assert placement.support == "right_shelf/middle"
    assert product.T_world_object[2, 3] == pytest.approx(T_slot[2, 3])  # settled on the board


def tilted_about_y(T: np.ndarray, tilt: float) -> np.ndarray:
    """T turned by `tilt` [rad] about its own y-axis (the planner's place tilt, 4.4.3): + leans the top to +x."""
    R = np.eye(4)
    R[:3, :3] = [[np.cos(tilt), 0, np.sin(tilt)], [0, 1, 0], [-np.sin(tilt), 0, np.cos(tilt)]]
    return T @ R


def test_a_placement_off_its_facing_is_reported(shelf_scene) -> None:
    cell, product_config, scene = shelf_scene
    T = cell.fixture("right_shelf").T_world_slot("middle", "center").copy()
    T[:3, 3] += T[:3, 1] * 0.04  # 4 cm sideways
    off, _ = released_at(scene, product_config, T)
    assert off.upright and not off.on_facing and off.offset == pytest.approx(0.04, abs=1e-6)


def test_a_box_let_go_slightly_tilted_rocks_back_upright_about_its_lowest_edge(shelf_scene) -> None:
    """P_A tilted 0.25 rad towards the robot: its CoM (0.068 m up) still projects inside the front edge
    (tan 0.25 < 0.025 / 0.068), so gravity turns it back onto its bottom face, the edge staying put."""
    cell, product_config, scene = shelf_scene
    T_slot = cell.fixture("right_shelf").T_world_slot("middle", "center")
    placement, product = released_at(scene, product_config, tilted_about_y(T_slot, 0.25))
    assert placement.state == "upright" and placement.tilt == pytest.approx(0.0, abs=1e-9)
    assert placement.release_tilt == pytest.approx(0.25)
    assert placement.on_facing and placement.offset < 0.01
    assert product.corners_world()[:, 2].min() == pytest.approx(T_slot[2, 3])


def test_a_box_let_go_tilted_beyond_its_footprint_with_nothing_near_falls_over(shelf_scene) -> None:
    """P_A tilted 0.45 rad towards the open front (tan 0.45 > 0.025 / 0.068): nothing stops it."""
    cell, product_config, scene = shelf_scene
    T_slot = cell.fixture("right_shelf").T_world_slot("middle", "center")
    placement, _ = released_at(scene, product_config, tilted_about_y(T_slot, 0.45))
    assert placement.state == "fallen" and not placement.on_facing
    assert placement.tilt == pytest.approx(np.pi / 2, abs=1e-6)


def test_a_box_falling_backwards_leans_on_the_back_panel_where_its_top_edge_meets_it(
    shelf_scene,
) -> None:
    """P_A 8 cm from the back panel, let go tilted 0.45 rad towards it: it turns about its back bottom edge
    (d from the panel) until the top back edge, `height` above that edge, touches the panel: height sin(tilt) = d."""
    cell, product_config, scene = shelf_scene
    shelf = cell.fixture("right_shelf")
    T_slot = shelf.T_world_slot("middle", "center").copy()
    to_back = 0.08  # back face of the box to the back panel [m]
    x_back_panel = -shelf.size[0] / 2 + 1.5 * shelf.board
    T_slot[:3, 3] += T_slot[:3, 0] * (x_back_panel + to_back + 0.025)
    placement, product = released_at(scene, product_config, tilted_about_y(T_slot, -0.45))
    assert placement.state == "leaning" and placement.leaning_on == "right_shelf/back"
    half_depth, height = 0.025, 0.14
    d = to_back + half_depth * (
        1 - np.cos(0.45)
    )  # the tilted box's back bottom edge is that far from the panel
    # within FALL_STEP and the 1 mm the boxes may touch by
    assert placement.tilt == pytest.approx(np.arcsin(d / height), abs=0.015)
    assert not placement.upright


def test_a_box_falling_sideways_leans_on_its_stocked_neighbour(shelf_scene) -> None:
    cell, product_config, scene = shelf_scene
    shelf = cell.fixture("right_shelf")
    T_slot = shelf.T_world_slot("middle", "center")
    T_neighbour = T_slot.copy()
    T_neighbour[:3, 3] += T_slot[:3, 1] * 0.09  # 2 cm between the two boxes' sides
    scene.products["stock"] = Product("stock", product_config, T_neighbour)
    R = np.eye(4)
    R[:3, :3] = [
        [1, 0, 0],
        [0, np.cos(0.6), -np.sin(0.6)],
        [0, np.sin(0.6), np.cos(0.6)],
    ]  # top towards -y...
    placement, _ = released_at(
        scene, product_config, T_slot @ np.linalg.inv(R)
    )  # ... so +y: the neighbour
    assert placement.state == "leaning" and placement.leaning_on == "stock"
    assert 0.6 < placement.tilt < 0.75


def test_opening_fingers_never_take_hold_of_a_product_that_turned_between_them(staged) -> None:
    """A released product that settles turned between the opening pads (its width along the grasp
    axis grown to the opening) stays where it rests: only closing pads pick (it was carried off
    the shelf by the next motion, to hang in the camera's view of the next pick)."""
    backend = staged
    backend.command_grasp_force(8.0)
    backend.advance(1.0)
    backend.command_gripper_velocity(0.05)
    backend.advance(0.1)
    assert [e.kind for e in backend.events()] == ["pick", "place"]
    product = backend.scene.products["pa"]
    T_turned = product.T_world_object.copy()
    c, s = np.cos(np.radians(10)), np.sin(np.radians(10))
    T_turned[:3, :3] = T_turned[:3, :3] @ np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    product.T_world_object = T_turned  # 0.07 m wide turned 10 deg: 0.078 m along the grasp axis
    backend.advance(1.0)  # the fingers open on past that
    assert [e.kind for e in backend.events()] == ["pick", "place"]
    assert backend.sim.object is None and product.T_object_grasp is None
    assert backend.gripper_state().width > 0.08
