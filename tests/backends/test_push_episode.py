"""A placed product pushed by the closed hand (end of 4.4.1): it slides on its board as far as the hand
presses it, stays in its facing, stops at the back panel, and is not picked by fingers not around it."""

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
    assert [e.kind for e in events] == ["push"], (
        events
    )  # the closed fingers are not around it: no pick
    push = events[0]
    assert push.cause == "pushed" and 0.03 - GAP - 0.003 <= push.data["moved"] <= 0.03 - GAP + 0.001
    product = backend.scene.products["pb"]
    x, y, z = slot_coordinates(T_slot, product.T_world_object)
    assert (
        x == pytest.approx(-push.data["moved"], abs=1e-4)
        and abs(y) < 0.002
        and z == pytest.approx(0.0)
    )
    assert product.T_world_object[2, 2] == pytest.approx(1.0) and abs(push.data["yaw"]) < 0.01
    assert (
        push.data["in_facing"]
        and push.data["facing"] == f"{SHELF}/{LAYER}/{FACING}"
        and push.data["upright"]
    )
    assert push.data["force"] == pytest.approx(0.3 * 0.25 * 9.81)  # mu_b m g


def test_a_push_into_the_back_panel_stops_the_product_there(
    closed_hand_before_p_b, cell_and_product
) -> None:
    backend, robot, T_slot, T_hand = closed_hand_before_p_b
    shelf = cell_and_product[0].fixture(SHELF)
    T_pushed = T_hand.copy()
    T_pushed[:3, 3] -= T_slot[:3, 0] * 0.14
    stream(backend, robot, T_pushed)
    stream(backend, robot, T_hand)
    push = backend.events()[-1]
    assert (
        push.kind == "push"
        and push.cause == "blocked"
        and push.data["blocked_by"] == f"{SHELF}/back"
    )
    x_back_face = slot_coordinates(T_slot, backend.scene.products["pb"].T_world_object)[0] - 0.03
    x_panel = -shelf.size[0] / 2 + 1.5 * shelf.board  # the back panel's face in the slot frame
    assert x_back_face == pytest.approx(x_panel, abs=0.002)
    assert push.data["moved"] < 0.14 - GAP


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
    """At 0.18 m the pads' friction (P_B's sim mu 0.8) no longer holds the face down:
    mu_b m g (h - mu_c d) = 0.097 N m > m g d/2 = 0.074 N m. It tilts as far as the hand advances
    (0.025 / 0.18 rad) while its CoM stays inside the edge, and falls back onto its bottom when let go."""
    backend, push = push_at(cell_and_product, 0.18, 0.03)
    assert push.kind == "push" and push.cause == "pushed" and not push.data["tipped"]
    assert push.data["state"] == "upright" and push.data["release_tilt"] == pytest.approx(
        0.025 / 0.18, abs=0.02
    )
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
