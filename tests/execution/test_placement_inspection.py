"""The camera's placement inspection on rendered scenes whose truth is known (the simulator's
camera, its seeded depth noise): the same verdict as the truth, the pose within millimetres."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from runner.api.observations import FINGERS
from runner.backends.sim.sim_backend import SimBackend
from runner.config.fixture import Box, Desk
from runner.config.task import PlaceTarget
from runner.config.types import Pose
from runner.execution.placement_inspection import (
    CAMERA,
    FAR_SLACK,
    OFF_FIXTURE,
    inspect,
    off_fixtures,
    ransac_plane,
    reaches,
)
from runner.execution.placement_observation import HELD, UNSEEN, observed, target_area
from runner.execution.placement_record import PLACE, estimate_errors, judged
from tests.execution.test_placement_verdict import leaning_back, shifted

CENTRE = PlaceTarget(fixture="left_shelf", layer="top", facing="center")
FRAME = "camera_optical_frame"


def fallen_forward(area) -> np.ndarray:
    """T_world_object (4, 4): fallen forward about its front bottom edge, label face down, its top
    out over the board's front edge."""
    T = np.eye(4)
    T[:3, :3] = [[0, 0, 1], [0, 1, 0], [-1, 0, 0]]
    T[:3, 3] = [area.size[0] / 2, 0.0, area.size[0] / 2]
    return area.T_world_target @ T


def T_world_camera(area, distance: float, rise: float) -> np.ndarray:
    """An optical frame (4, 4) `distance` [m] in front of the target's centre, `rise` [m] above it,
    looking at it (x right, y down)."""
    T_target = area.T_world_target
    centre = T_target[:3, 3] + T_target[:3, 2] * area.size[2] / 2
    eye = centre + distance * T_target[:3, 0] + [0.0, 0.0, rise]
    z = (centre - eye) / np.linalg.norm(centre - eye)
    x = np.cross(z, [0.0, 0.0, -1.0])
    x /= np.linalg.norm(x)
    T = np.eye(4)
    T[:3, :3] = np.column_stack([x, np.cross(z, x), z])
    T[:3, 3] = eye
    return T


@pytest.fixture(scope="module")
def cell_view(shipped):
    """A simulator of the shipped cell (seeded camera noise), P_B's target area, fixture boxes."""
    backend = SimBackend.from_cell(shipped.cell, seed=11)
    area = target_area(shipped.cell, CENTRE, shipped.products["P_B"])
    boxes = [b for f in shipped.cell.fixtures for b in f.collision_boxes()]
    return backend, area, boxes, shipped.products["P_B"]


def seen_at(cell_view, T_world_object, area=None, distance=0.35, rise=0.0):
    """(camera observation, truth observation) of P_B rendered at T_world_object."""
    backend, own_area, boxes, product = cell_view
    area = area or own_area
    backend.scene.products.clear()
    backend.add_product("pb", product, T_world_object)
    T_camera = T_world_camera(own_area, distance, rise)
    image = backend.camera.render(T_camera, backend.scene, 0.0, FRAME)
    truth = observed("ground_truth", T_world_object, area)
    return inspect(image, T_camera, area, boxes, (0.0, 0.0)), truth


@pytest.mark.parametrize(
    "case, verdict",
    [
        ("upright", "success"),
        ("3 cm sideways", "placed_off_facing"),
        ("leaning back 0.5 rad as asked", "success"),
        ("leaning back 0.5 rad unasked", "placed_tilted"),
        ("fallen forward", "placed_tilted"),
    ],
)
@pytest.mark.parametrize("rise", [0.0, 0.12])
def test_the_camera_judges_a_rendered_placement_as_its_truth_within_millimetres(
    cell_view, case, verdict, rise
) -> None:
    area = cell_view[1]
    poses = {
        "upright": shifted(area, 0.004, -0.003),
        "3 cm sideways": shifted(area, 0.0, 0.03),
        "leaning back 0.5 rad as asked": leaning_back(area, 0.5),
        "leaning back 0.5 rad unasked": leaning_back(area, 0.5),
        "fallen forward": fallen_forward(area),
    }
    asking = dataclasses.replace(area, asked_tilt=-0.5 if case.endswith("as asked") else 0.0)
    camera, truth = seen_at(cell_view, poses[case], asking, rise=rise)
    assert judged(PLACE, camera, asking) == judged(PLACE, truth, asking) == verdict
    errors = estimate_errors(camera, truth)
    assert errors["tilt_error"] < 0.02 and camera.state == truth.state
    assert errors["position_error"] < (0.004 if truth.state != "fallen" else 0.03)


def T_world_camera_above(area, elevation: float, distance: float) -> np.ndarray:
    """An optical frame (4, 4) `distance` [m] from the target's centre, `elevation` [rad] above its
    front (pi/2: straight above, as a top grasp leaves the camera), looking at it (x along the
    facing's width)."""
    T_target = area.T_world_target
    centre = T_target[:3, 3] + T_target[:3, 2] * area.size[2] / 2
    towards_eye = np.cos(elevation) * T_target[:3, 0] + np.sin(elevation) * T_target[:3, 2]
    T = np.eye(4)
    T[:3, :3] = np.column_stack(
        [T_target[:3, 1], np.cross(-towards_eye, T_target[:3, 1]), -towards_eye]
    )
    T[:3, 3] = centre + distance * towards_eye
    return T


@pytest.mark.parametrize(
    "case, verdict",
    [
        ("upright", "success"),
        ("3 cm sideways", "placed_off_facing"),
        ("2.5 cm deeper", "placed_off_facing"),
        ("leaning back 0.5 rad as asked", "success"),
        ("leaning back 0.5 rad unasked", "placed_tilted"),
        ("fallen forward", "placed_tilted"),
    ],
)
@pytest.mark.parametrize("elevation", [np.pi / 4, np.pi / 2])
def test_seen_from_above_the_top_face_gives_the_truth_s_verdict_within_millimetres(
    cell_view, case, verdict, elevation
) -> None:
    """A top-down placement's view: the top face (alone from straight above) is fitted; a product
    fallen forward, its top out of the image, is placed by the bottom end of the face it lies on."""
    backend, area, boxes, product = cell_view
    poses = {
        "upright": shifted(area, 0.004, -0.003),
        "3 cm sideways": shifted(area, 0.0, 0.03),
        "2.5 cm deeper": shifted(area, -0.025, 0.0),
        "leaning back 0.5 rad as asked": leaning_back(area, 0.5),
        "leaning back 0.5 rad unasked": leaning_back(area, 0.5),
        "fallen forward": fallen_forward(area),
    }
    asking = dataclasses.replace(area, asked_tilt=-0.5 if case.endswith("as asked") else 0.0)
    backend.scene.products.clear()
    backend.add_product("pb", product, poses[case])
    T_camera = T_world_camera_above(area, elevation, 0.3)
    image = backend.camera.render(T_camera, backend.scene, 0.0, FRAME)
    camera = inspect(image, T_camera, asking, boxes, (0.0, 0.0))
    truth = observed("ground_truth", poses[case], asking)
    assert judged(PLACE, camera, asking) == judged(PLACE, truth, asking) == verdict
    errors = estimate_errors(camera, truth)
    assert errors["tilt_error"] < 0.01 and camera.state == truth.state
    assert errors["position_error"] < (0.001 if truth.state != "fallen" else 0.003)


def test_the_inspection_is_seeded_the_same_image_gives_the_same_estimate(cell_view) -> None:
    backend, area, boxes, product = cell_view
    backend.scene.products.clear()
    backend.add_product("pb", product, leaning_back(area, 0.3))
    T_camera = T_world_camera(area, 0.3, 0.05)
    image = backend.camera.render(T_camera, backend.scene, 0.0, FRAME)
    first, second = (inspect(image, T_camera, area, boxes, (0.0, 0.0), seed=4) for _ in range(2))
    assert np.array_equal(first.T_world_object, second.T_world_object) and first.points > 1000


def test_an_empty_facing_is_unseen(cell_view) -> None:
    backend, area, boxes, _ = cell_view
    backend.scene.products.clear()
    T_camera = T_world_camera(area, 0.35, 0.0)
    image = backend.camera.render(T_camera, backend.scene, 0.0, FRAME)
    assert inspect(image, T_camera, area, boxes, (0.0, 0.0)).state == UNSEEN


def test_a_product_still_in_the_fingers_is_felt_by_the_pads_whatever_the_camera_sees(
    shipped, cell_view
) -> None:
    """Grasped with 5 N the pads read the load: the inspection says held, the verdict off facing."""
    backend = SimBackend.from_cell(shipped.cell, seed=2)
    T_object_grasp = np.eye(4)
    T_object_grasp[:3, :3] = [[1, 0, 0], [0, 0, -1], [0, 1, 0]]
    T_object_grasp[:3, 3] = [0.0, 0.0, 0.14]
    backend.attach_object(shipped.products["P_B"], T_object_grasp, f_n=5.0)
    backend.advance(0.05)
    loads = tuple(backend.finger_wrench(f).f_n for f in FINGERS)
    _, area, boxes, product = cell_view
    cell_view[0].scene.products.clear()
    cell_view[0].add_product("pb", product, area.T_world_target)
    T_camera = T_world_camera(area, 0.35, 0.0)
    image = cell_view[0].camera.render(T_camera, cell_view[0].scene, 0.0, FRAME)
    seen = inspect(image, T_camera, area, boxes, loads)
    assert min(loads) > 1.0 and seen.state == HELD
    assert judged(PLACE, seen, area) == "placed_off_facing"
    assert inspect(image, T_camera, area, boxes, (0.01, -0.02)).source == CAMERA


@pytest.mark.parametrize("along, verdict", [(0.0, "success"), (0.14, "placed_off_facing")])
def test_on_a_desk_the_product_must_stand_on_its_top(shipped, along, verdict) -> None:
    """P_A on a 30 cm desk: in the middle it is placed; 14 cm off the middle it overhangs the edge."""
    desk = Desk(type="desk", name="desk", pose=Pose(xyz=[0.5, 0.4, 0.0]), size=[0.3, 0.4, 0.5])
    cell = shipped.cell.model_copy(update={"fixtures": [desk]})
    backend, product = SimBackend.from_cell(cell, seed=5), shipped.products["P_A"]
    area = target_area(cell, PlaceTarget(fixture="desk"), product)
    T = area.T_world_target.copy()
    T[:3, 3] += along * area.T_world_target[:3, 0]
    backend.add_product("pa", product, T)
    T_camera = T_world_camera(area, 0.35, 0.1)
    image = backend.camera.render(T_camera, backend.scene, 0.0, FRAME)
    camera = inspect(image, T_camera, area, desk.collision_boxes(), (0.0, 0.0))
    truth = observed("ground_truth", T, area)
    assert judged(PLACE, camera, area) == judged(PLACE, truth, area) == verdict
    assert estimate_errors(camera, truth)["position_error"] < 0.004


def _board(centre, size, yaw: float = 0.0) -> Box:
    T = np.eye(4)
    T[:3, :3] = [[np.cos(yaw), -np.sin(yaw), 0.0], [np.sin(yaw), np.cos(yaw), 0.0], [0, 0, 1]]
    T[:3, 3] = centre
    return Box("board", T, np.asarray(size, float))


def test_off_fixtures_drops_the_points_within_the_margin_of_a_box_and_skips_boxes_out_of_reach():
    rng = np.random.default_rng(3)
    points = rng.uniform(-0.2, 0.2, (2000, 3))
    near, far = _board([0.0, 0.0, -0.2], [0.3, 0.3, 0.02], 0.4), _board([5.0, 0, 0], [1, 1, 1])
    kept = off_fixtures(points, [near, far])
    T = near.T_world_box
    local = np.abs((points - T[:3, 3]) @ T[:3, :3]) - near.size / 2
    outside = np.linalg.norm(np.maximum(local, 0.0), axis=1) > OFF_FIXTURE
    assert 0 < len(kept) < len(points)
    np.testing.assert_array_equal(kept, points[outside])
    low, high = points.min(axis=0), points.max(axis=0)
    assert reaches(near, low, high, OFF_FIXTURE) and not reaches(far, low, high, OFF_FIXTURE)


def test_a_box_just_past_the_margin_of_the_points_is_out_of_reach_and_just_within_it_is_not():
    low, high = np.zeros(3), np.ones(3)
    gap = OFF_FIXTURE + 2 * FAR_SLACK  # between the points' bounds and the box's face [m]
    assert not reaches(
        _board([1.0 + gap + 0.05, 0.5, 0.5], [0.1, 0.1, 0.1]), low, high, OFF_FIXTURE
    )
    assert reaches(_board([1.0 + OFF_FIXTURE + 0.05, 0.5, 0.5], [0.1] * 3), low, high, OFF_FIXTURE)


def test_the_plane_ransac_finds_the_plane_most_points_lie_on_among_outliers():
    rng = np.random.default_rng(5)
    plane = np.column_stack([rng.uniform(0, 0.1, 600), rng.uniform(0, 0.1, 600), np.zeros(600)])
    plane[:, 2] += rng.normal(0.0, 0.001, 600)
    points = np.vstack([plane, rng.uniform(0, 0.1, (300, 3))])
    fit = ransac_plane(points, np.array([0.05, 0.05, 1.0]), np.random.default_rng(0))
    np.testing.assert_allclose(fit.normal, [0.0, 0.0, 1.0], atol=0.02)
    assert fit.inliers[:600].mean() > 0.95 and fit.inliers[600:].mean() < 0.2
