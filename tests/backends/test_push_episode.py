"""A placed product pushed by the closed hand (end of 4.4.1), MuJoCo doing the pushing: it slides on
its board as far as the hand presses it, stays in its facing, stops at the back panel, tilts or
tips when pushed high, and is not picked by fingers not around it; the events name the bodies."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from runner.backends.sim.sim_backend import SimBackend
from runner.config.loader import ConfigLoader
from runner.execution.timed_cartesian_move import interpolated_move
from runner.planning.ik import ik_solutions
from runner.registry import SkillRegistry
from runner.robot import Robot

ROOT = Path(__file__).resolve().parents[2]
SHELF, LAYER, FACING = "left_shelf", "top", "center"
HEIGHT = 0.08  # grasp origin above the board: the camera under the hand clears it
PADS = 0.025  # the closed pads' front ahead of the grasp origin [m]
GAP = 0.005


@pytest.fixture(scope="module")
def cell_and_product():
    loader = ConfigLoader(SkillRegistry())
    cell = loader.load(ROOT / "cells" / "action_cube.yaml", "cell")
    return cell, loader.load(ROOT / "objects" / "P_B.yaml", "object"), Robot.from_cell(cell)


def T_world_hand(
    T_slot: np.ndarray, grasp_pose: np.ndarray, gap: float, height: float
) -> np.ndarray:
    """The front grasp's orientation, `height` above the board, the closed pads `gap` [m] before P_B's face."""
    T = T_slot @ grasp_pose
    T[:3, 3] = T_slot[:3, 3] + T_slot[:3, 0] * (0.03 + gap + PADS)
    T[2, 3] = T_slot[2, 3] + height
    return T


def stream(
    backend: SimBackend, robot: Robot, T_world_goal: np.ndarray, speed: float = 0.03
) -> None:
    """Cartesian move of the grasp frame (the base is the world frame in this cell), streamed at 100 Hz."""
    move = interpolated_move(robot, backend.joint_state().position, T_world_goal, speed, 0.5)
    for t in np.arange(0.01, move.duration + 1e-9, 0.01):
        backend.command_joint_positions(move.spline(t))
        backend.advance(0.01)
    backend.advance(0.5)


def closed_hand_at(cell_and_product, height: float):
    """P_B upright on its facing, the closed hand GAP before its front face, `height` [m] above the board."""
    cell, product, robot = cell_and_product
    T_slot = cell.fixture(SHELF).T_world_slot(LAYER, FACING)
    T_hand = T_world_hand(T_slot, product.grasp("front").pose.matrix(), GAP, height)
    q = ik_solutions(
        robot,
        robot.grasp_frame,
        T_hand,
        robot.full_q(np.asarray(cell.robot.home)),
        robot.index.arm,
        np.random.default_rng(0),
    )[0][robot.index.arm]
    backend = SimBackend.from_cell(cell, q0=q)
    backend.command_gripper_velocity(-0.05)
    backend.advance(2.5)
    backend.command_gripper_velocity(0.0)
    backend.add_product("pb", product, T_slot)
    return backend, robot, T_slot, T_hand


@pytest.fixture
def closed_hand_before_p_b(cell_and_product):
    return closed_hand_at(cell_and_product, HEIGHT)


def slot_coordinates(T_slot: np.ndarray, T_world_object: np.ndarray) -> np.ndarray:
    """The product origin in the slot frame (x to the front, y across) [m]."""
    return np.linalg.solve(T_slot, T_world_object[:, 3])[:3]


def test_a_3_cm_push_moves_the_product_3_cm_less_the_gap_straight_into_its_facing(
    closed_hand_before_p_b,
) -> None:
    backend, robot, T_slot, T_hand = closed_hand_before_p_b
    T_pushed = T_hand.copy()
    T_pushed[:3, 3] -= T_slot[:3, 0] * 0.03
    stream(backend, robot, T_pushed)
    stream(backend, robot, T_hand)
    events = backend.events()
    assert [e.kind for e in events if e.kind != "contact"] == ["push"], events  # no pick
    touched = {tuple(e.data["bodies"]) for e in events if e.kind == "contact"}
    assert ("pb", "wsg_finger_left") in touched and all(e.cause == "arm" for e in events[:-1])
    push = events[-1]
    assert push.cause == "pushed" and 0.03 - GAP - 0.003 <= push.data["moved"] <= 0.03 - GAP + 0.001
    product = backend.scene.products["pb"]
    x, y, z = slot_coordinates(T_slot, product.T_world_object)
    assert x == pytest.approx(-push.data["moved"], abs=2e-3) and abs(y) < 0.002
    assert z == pytest.approx(0.0, abs=1e-4)  # MuJoCo's soft contact: within 0.1 mm of the board
    assert product.T_world_object[2, 2] == pytest.approx(1.0) and abs(push.data["yaw"]) < 0.01
    assert push.data["in_facing"] and push.data["facing"] == f"{SHELF}/{LAYER}/{FACING}"
    assert push.data["upright"] and push.data["by"].startswith("wsg_finger")
    # Sliding it takes about mu_b m g (0.74 N) in all, shared by the fingers and the pads.
    assert 0.1 < push.data["force"] < 2.0


def test_a_push_into_the_back_panel_stops_the_product_there(
    closed_hand_before_p_b, cell_and_product
) -> None:
    """The hand stops 2 mm past where P_B's back face meets the panel: P_B stops at the panel."""
    backend, robot, T_slot, T_hand = closed_hand_before_p_b
    shelf = cell_and_product[0].fixture(SHELF)
    x_panel = -shelf.size[0] / 2 + 1.5 * shelf.board  # the back panel's face in the slot frame
    T_pushed = T_hand.copy()
    T_pushed[:3, 3] -= T_slot[:3, 0] * (GAP + (-0.03 - x_panel) + 0.002)
    stream(backend, robot, T_pushed)
    stream(backend, robot, T_hand)
    push = backend.events()[-1]
    assert push.kind == "push" and push.cause == "blocked"
    assert push.data["blocked_by"] == f"{SHELF}/back" and push.data["upright"]
    x_back_face = slot_coordinates(T_slot, backend.scene.products["pb"].T_world_object)[0] - 0.03
    assert x_back_face == pytest.approx(x_panel, abs=0.002)


def push_at(cell_and_product, height: float, stroke: float):
    """The closed hand `height` above the board pushes P_B by `stroke` [m] from GAP off its face and comes back."""
    backend, robot, T_slot, T_hand = closed_hand_at(cell_and_product, height)
    T_pushed = T_hand.copy()
    T_pushed[:3, 3] -= T_slot[:3, 0] * stroke
    stream(backend, robot, T_pushed)
    stream(backend, robot, T_hand)
    return backend, backend.events()[-1]


def test_a_push_near_the_top_tilts_p_b_about_its_far_edge_and_let_go_it_rocks_back(
    cell_and_product,
) -> None:
    """At 0.18 m the friction of the hand's contact no longer holds the face down: P_B tilts about its
    far edge about as far as the hand advances (0.025 / 0.18 rad), the quasi-static estimate, while its
    CoM stays inside the edge, and falls back onto its bottom when let go."""
    backend, push = push_at(cell_and_product, 0.18, 0.03)
    assert push.kind == "push" and push.cause == "pushed" and not push.data["tipped"]
    assert push.data["state"] == "upright"
    assert push.data["release_tilt"] == pytest.approx(0.025 / 0.18, abs=0.02)
    assert push.data["moved"] < 0.01  # it turned about its far edge instead of sliding
    assert backend.scene.products["pb"].T_world_object[2, 2] == pytest.approx(1.0)


def test_pushed_on_near_the_top_p_b_tips_over_its_far_edge_onto_the_back_panel(
    cell_and_product,
) -> None:
    """8 cm at 0.18 m turns it past its CoM (0.32 rad over the edge): it falls until its top meets the back
    panel 9 cm behind it."""
    _, push = push_at(cell_and_product, 0.18, 0.08)
    assert push.kind == "push" and push.cause == "tipped" and push.data["tipped"]
    assert push.data["state"] == "leaning" and push.data["leaning_on"] == f"{SHELF}/back"
    assert push.data["tilt"] == pytest.approx(np.arcsin(0.09 / 0.19), abs=0.03)


def test_a_push_shoves_the_neighbour_behind_and_the_events_name_both(
    closed_hand_before_p_b, cell_and_product
) -> None:
    """A second P_B 1 cm behind the pushed one: a 3 cm push closes the gap and shoves it ~1.5 cm
    deeper; the push is blocked by it and a "products" contact names the two."""
    backend, robot, T_slot, T_hand = closed_hand_before_p_b
    T_behind = T_slot.copy()
    T_behind[:3, 3] -= T_slot[:3, 0] * (0.06 + 0.01)  # P_B is 6 cm deep
    backend.add_product("behind", cell_and_product[1], T_behind)
    T_pushed = T_hand.copy()
    T_pushed[:3, 3] -= T_slot[:3, 0] * 0.03
    stream(backend, robot, T_pushed)
    stream(backend, robot, T_hand)
    shoved = slot_coordinates(T_behind, backend.scene.products["behind"].T_world_object)
    assert -0.03 + GAP < shoved[0] < -0.005  # about 3 cm less the gap and the 1 cm between them
    push = next(e for e in backend.events() if e.kind == "push" and e.data["product"] == "pb")
    assert push.cause == "blocked" and push.data["blocked_by"] == "behind"
    contact = [e for e in backend.events() if e.kind == "contact" and e.cause == "products"]
    assert contact and contact[0].data["bodies"] == ["behind", "pb"]
