"""Viewpoints on a placed product, on the UR5e cell whose top grasp leaves the camera looking
straight down beside the product: the camera as it is does not see it, a turned viewpoint does,
and from every viewpoint kept the camera's verdict on a rendered scene is the truth's."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from runner.backends.sim.sim_backend import SimBackend
from runner.config import ConfigLoader
from runner.config.task import PlaceTarget
from runner.execution.placement_inspection import inspect
from runner.execution.placement_observation import UNSEEN, observed, target_area
from runner.execution.placement_record import PLACE, estimate_errors, judged
from runner.registry import SkillRegistry
from skills.look_viewpoint import (
    in_image,
    in_sight,
    rotation_between,
    sees_target,
    target_centre,
    target_corners,
    viewpoints,
)

ROOT = Path(__file__).resolve().parents[2]
FRAME = "camera_optical_frame"
# The UR5e's optical frame after P_B's top-down release onto left_shelf/top/center (measured on
# the simulator): looking straight down, 14 cm nearer the base than the product, 25 cm over the
# board.
T_WORLD_CAMERA_RELEASED = np.array(
    [[1.0, 0.0, 0.0, 0.22], [0.0, -1.0, 0.0, 0.349], [0.0, 0.0, -1.0, 0.70], [0.0, 0.0, 0.0, 1.0]]
)
DISTANCES = [0.37, 0.30, 0.22]  # [m], LOOK_SHORTER of P_B's look distance


@pytest.fixture(scope="module")
def ur5e():
    """The UR5e task's cell, its fixture boxes and P_B's area on left_shelf/top/center."""
    loaded = ConfigLoader(SkillRegistry.default()).load_task(ROOT / "tasks" / "refill_ur5e.yaml")
    cell, product = loaded.cell, loaded.products["P_B"]
    target = PlaceTarget(fixture="left_shelf", layer="top", facing="center")
    area = target_area(cell, target, product)
    boxes = [b for f in cell.fixtures for b in f.collision_boxes()]
    return cell, product, area, boxes


@pytest.mark.parametrize(
    "a, b",
    [
        ([0, 0, 1], [0, 1, 0]),
        ([1, 0, 0], [1, 0, 0]),
        ([0, 0, -1], [0, 0, 1]),
        ([0.6, 0, 0.8], [0, -0.8, -0.6]),
    ],
)
def test_rotation_between_takes_one_unit_vector_onto_the_other(a, b) -> None:
    R = rotation_between(np.array(a, float), np.array(b, float))
    assert (
        np.allclose(R @ a, b)
        and np.allclose(R.T @ R, np.eye(3))
        and np.isclose(np.linalg.det(R), 1.0)
    )


def test_every_viewpoint_puts_the_target_centre_on_its_optical_axis(ur5e) -> None:
    _, _, area, _ = ur5e
    centre = target_centre(area)
    views = viewpoints(T_WORLD_CAMERA_RELEASED, area, DISTANCES)
    assert np.array_equal(views[len(DISTANCES)], T_WORLD_CAMERA_RELEASED)  # the camera as it is
    for T in views[: len(DISTANCES)] + views[len(DISTANCES) + 1 :]:
        to_centre = centre - T[:3, 3]
        assert np.allclose(np.cross(T[:3, 2], to_centre), 0.0, atol=1e-9)
        assert to_centre @ T[:3, 2] > 0.0 and np.allclose(T[:3, :3].T @ T[:3, :3], np.eye(3))


def test_the_camera_looking_down_beside_the_product_does_not_see_it_a_turned_one_does(ur5e) -> None:
    cell, _, area, boxes = ur5e
    assert not sees_target(T_WORLD_CAMERA_RELEASED, area, boxes, cell.camera)
    views = viewpoints(T_WORLD_CAMERA_RELEASED, area, DISTANCES)
    turned = [T for T in views[len(DISTANCES) + 1 :] if sees_target(T, area, boxes, cell.camera)]
    assert len(turned) >= 3
    assert any(abs(T[2, 2]) < 0.9 for T in turned)  # an oblique view, not only from above


def test_a_board_above_hides_a_bottom_facing_from_straight_above_not_from_its_front(ur5e) -> None:
    cell, product, _, boxes = ur5e
    area = target_area(
        cell, PlaceTarget(fixture="left_shelf", layer="bottom", facing="center"), product
    )
    centre, corners = target_centre(area), target_corners(area, -0.01, -0.01)
    assert not in_sight(centre + [0.0, 0.0, 0.5], corners, boxes)
    assert in_sight(centre + 0.5 * area.T_world_target[:3, 0], corners, boxes)


def test_a_point_behind_the_camera_is_not_in_its_image(ur5e) -> None:
    cell, _, area, _ = ur5e
    corners = target_corners(area, 0.0)
    above = T_WORLD_CAMERA_RELEASED.copy()
    above[:3, 3] = target_centre(area) + [0.0, 0.0, 0.4]
    assert in_image(above, corners, cell.camera)
    below = above.copy()
    below[2, 3] = area.T_world_target[2, 3] - 0.05
    assert not in_image(below, corners, cell.camera)


def test_from_every_viewpoint_that_sees_the_target_the_camera_judges_as_the_truth(ur5e) -> None:
    """P_B rendered upright 4 mm and 3 mm off its target: the camera as the release left it sees
    nothing there (the failure this fixes); every kept view, top-down to the front, gives success,
    the pose within a millimetre and the tilt within 0.01 rad."""
    cell, product, area, boxes = ur5e
    backend = SimBackend.from_cell(cell, seed=3)
    T_world_object = area.T_world_target.copy()
    T_world_object[:3, 3] += area.T_world_target[:3, :2] @ [0.004, -0.003]
    backend.add_product("pb", product, T_world_object)
    truth = observed("ground_truth", T_world_object, area)
    released = backend.camera.render(T_WORLD_CAMERA_RELEASED, backend.scene, 0.0, FRAME)
    assert inspect(released, T_WORLD_CAMERA_RELEASED, area, boxes, (0.0, 0.0)).state == UNSEEN
    kept = [
        T
        for T in viewpoints(T_WORLD_CAMERA_RELEASED, area, DISTANCES)
        if sees_target(T, area, boxes, cell.camera)
    ]
    assert len(kept) >= 3
    for T in kept:
        image = backend.camera.render(T, backend.scene, 0.0, FRAME)
        camera = inspect(image, T, area, boxes, (0.0, 0.0))
        errors = estimate_errors(camera, truth)
        assert judged(PLACE, camera, area) == judged(PLACE, truth, area) == "success"
        assert errors["position_error"] < 0.001 and errors["tilt_error"] < 0.01, T
