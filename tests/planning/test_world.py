"""The collision world: self-collision matrix, fixtures, the held object and its allowed contacts."""

from __future__ import annotations

import numpy as np
import pytest

from runner.robot import Robot
from runner.world import HELD_OBJECT, NO_CLEARANCE, Clearance, World
from tests.planning import scenes
from tests.shipped import shipped_robot


@pytest.fixture(scope="module")
def robot() -> Robot:
    return shipped_robot()


@pytest.mark.parametrize("arm", [scenes.HOME, np.zeros(7)])
def test_no_self_collision_at_home_or_zero(robot, arm):
    assert World(robot, []).colliding_pairs(robot.full_q(arm)) == []


def test_adjacent_links_are_excluded_but_the_gripper_can_hit_the_upper_arm(robot):
    world = World(robot, [])
    names = {
        (world.geom.geometryObjects[p.first].name, world.geom.geometryObjects[p.second].name)
        for p in world.geom.collisionPairs
    }
    assert ("iiwa_link_1_0", "iiwa_link_2_0") not in names
    rng = np.random.default_rng(0)
    hits = [
        pair
        for arm in rng.uniform(robot.lower, robot.upper, (2000, 7))
        if world.in_collision(robot.full_q(arm))
        for pair in world.colliding_pairs(robot.full_q(arm))
    ]
    assert any("wsg" in a + b for a, b in hits)  # self-collisions exist and involve the gripper


def test_arm_collides_with_a_fixture_in_its_way(robot):
    q = robot.full_q(scenes.HOME)
    grasp = robot.frame_pose(q, "grasp_frame")[:3, 3]
    world = World(robot, [scenes.box("obstacle", tuple(grasp), (0.1, 0.1, 0.1))])
    assert world.in_collision(q)
    assert ("wsg_fingertip_left_0", "obstacle") in world.colliding_pairs(q)


def test_fingers_may_touch_the_held_object_but_the_palm_may_not(robot):
    held = scenes.held(scenes.pose(*scenes.TOP_GRASP))
    world = World(robot, [], held)
    q = robot.full_q(scenes.HOME, 0.0, held.opening)
    assert not world.in_collision(q)
    # Turning the object by pi about the grasp axis swings it into the palm.
    assert world.in_collision(robot.full_q(scenes.HOME, np.pi, held.opening))


def test_held_object_pose_follows_grasp_and_virtual_joint(robot):
    T_object_grasp = scenes.pose(*scenes.TOP_GRASP)
    world = World(robot, [], scenes.held(T_object_grasp))
    q = robot.full_q(scenes.HOME, 0.0, world.held.opening)
    T_world_grasp = robot.frame_pose(q, "grasp_frame")
    assert np.allclose(world.object_pose(q) @ T_object_grasp, T_world_grasp)


def _first_free_shift(robot, q, direction: np.ndarray, world_of) -> float:
    """Smallest shift [m] (1 mm steps) along `direction` from the grasp point of a cube free at zero clearance."""
    centre = robot.frame_pose(q, "grasp_frame")[:3, 3]
    for shift in np.arange(0.0, 0.3, 0.001):
        if not world_of(tuple(centre + shift * direction), NO_CLEARANCE).in_collision(q):
            return float(shift)
    raise AssertionError("the cube never came free")


@pytest.mark.parametrize(
    "held, clearance", [(False, Clearance(robot=0.01)), (True, Clearance(held_object=0.01))]
)
def test_clearance_makes_a_box_closer_than_it_count_as_a_collision(robot, held, clearance):
    obj = scenes.held(scenes.pose(*scenes.TOP_GRASP)) if held else None
    q = robot.full_q(scenes.HOME, 0.0, obj.opening if held else 0.04)
    world_of = lambda c, clear: World(robot, [scenes.box("near", c, (0.1, 0.1, 0.1))], obj, clear)  # noqa: E731
    down = np.array([0.0, 0.0, -1.0])
    shift = _first_free_shift(robot, q, down, world_of)
    centre = robot.frame_pose(q, "grasp_frame")[:3, 3]
    near = tuple(centre + (shift + 0.002) * down)  # ~2 mm from the closest geometry
    assert not world_of(near, NO_CLEARANCE).in_collision(q)
    assert world_of(near, clearance).in_collision(q)
    moving = {a if b == "near" else b for a, b in world_of(near, clearance).colliding_pairs(q)}
    assert (HELD_OBJECT in moving) == held
    assert not world_of(tuple(centre + (shift + 0.015) * down), clearance).in_collision(q)


def test_collisions_in_words_put_the_moving_part_first_and_name_the_box_as_written(robot):
    q = robot.full_q(scenes.HOME)
    grasp = robot.frame_pose(q, "grasp_frame")[:3, 3]
    words = "the board of layer 'top' of shelf 's'"
    world = World(robot, [scenes.box("s/top", tuple(grasp), (0.1, 0.1, 0.1))._replace(what=words)])
    assert f"the robot's link 'wsg_fingertip_left' hits {words}" in world.collisions(q)
    unnamed = World(robot, [scenes.box("crate", tuple(grasp), (0.1, 0.1, 0.1))])
    assert "the robot's link 'wsg_fingertip_left' hits 'crate'" in unnamed.collisions(q)


def test_common_collisions_count_how_many_configurations_each_blocks(robot):
    held = scenes.held(scenes.pose(*scenes.TOP_GRASP))
    q = robot.full_q(scenes.HOME, 0.0, held.opening)
    centre = tuple(robot.frame_pose(q, "grasp_frame")[:3, 3] + [0.0, 0.0, -0.06])
    world = World(
        robot, [scenes.box("wall", centre, (0.02, 0.3, 0.02))._replace(what="the wall")], held
    )
    free = robot.full_q(np.zeros(7), 0.0, held.opening)
    hits = world.common_collisions([q, q, free])
    assert hits and all(h.endswith("(in 2 of 3)") for h in hits)
    assert any(h.startswith("the held product hits the wall") for h in hits)


def _random_states(robot, held, n: int, seed: int) -> np.ndarray:
    """Seeded uniform arm configurations (augmented q) inside the joint limits, pivot random."""
    rng = np.random.default_rng(seed)
    opening = held.opening if held is not None else 0.04
    return [
        robot.full_q(arm, rng.uniform(-np.pi, np.pi), opening)
        for arm in rng.uniform(robot.lower, robot.upper, (n, 7))
    ]


@pytest.mark.parametrize("clearance", [NO_CLEARANCE, Clearance(robot=0.03, held_object=0.03)])
def test_the_broad_phase_check_agrees_with_checking_every_pair(robot, clearance):
    scene = scenes.narrow_shelf(robot)
    world = scene.world.with_clearance(clearance)
    states = _random_states(robot, world.held, 1500, seed=3)
    answers = [(world.in_collision(q), bool(world.colliding_pairs(q))) for q in states]
    assert all(broad == every for broad, every in answers)
    assert 0.2 < np.mean([every for _, every in answers]) < 0.9  # both answers occur often


def test_the_broad_phase_keeps_a_pair_closer_than_its_margin_though_their_boxes_are_apart(robot):
    # States free without clearance but not with it: only the margin makes them collide, so a
    # broad phase culling on the shapes' own bounding boxes would call them free.
    scene = scenes.narrow_shelf(robot)
    bare = scene.world.with_clearance(NO_CLEARANCE)
    kept = scene.world.with_clearance(Clearance(robot=0.05, held_object=0.05))
    states = _random_states(robot, bare.held, 3000, seed=4)
    margin_only = [q for q in states if not bare.in_collision(q) and kept.colliding_pairs(q)]
    assert len(margin_only) > 20
    assert all(kept.in_collision(q) for q in margin_only)
