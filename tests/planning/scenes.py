"""Python-built test scenes of figure 4.11 (no YAML): boxes, a held product and start poses."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from runner.config.fixture import Box
from runner.config.types import rpy_to_matrix
from runner.robot import Robot
from runner.world import HeldObject, World

HOME = np.array([0.0, 0.35, 0.0, -1.45, 0.0, 1.2, 0.0])
SIZE = np.array([0.05, 0.07, 0.14])  # P_A-like box [m]
COM = np.array([0.0, 0.0, 0.07])
TOP_GRASP = (0.0, 0.0, 0.115, -np.pi / 2, np.pi / 2, 0.0)  # T_object_grasp: xyz, rpy


def pose(
    x: float, y: float, z: float, roll: float = 0.0, pitch: float = 0.0, yaw: float = 0.0
) -> np.ndarray:
    """4x4 transform from xyz [m] and URDF rpy [rad]."""
    T = np.eye(4)
    T[:3, :3] = rpy_to_matrix(roll, pitch, yaw)
    T[:3, 3] = (x, y, z)
    return T


def box(name: str, centre: tuple[float, float, float], size: tuple[float, float, float]) -> Box:
    """Axis-aligned obstacle."""
    return Box(name, pose(*centre), np.array(size, float))


def held(T_object_grasp: np.ndarray) -> HeldObject:
    """The P_A-like product held with the given grasp (fingers closing along its y)."""
    return HeldObject("product", SIZE, np.linalg.inv(T_object_grasp), COM, SIZE[1] / 2)


class Scene(NamedTuple):
    """A world with a held product, the arm start q0 (7,) and the object goal T_world_object."""

    world: World
    q0: np.ndarray
    T_goal: np.ndarray


def floor() -> Box:
    """The table top the robot stands on (z = 0)."""
    return box("floor", (0.3, 0.0, -0.05), (1.6, 1.6, 0.1))


def shelf(x: float, board_z: float, clearance: float, back: bool = True) -> list[Box]:
    """Open shelf in front of the robot (front face at x - 0.15): a board, a board above, back panel."""
    boxes = [
        box("board", (x, 0.0, board_z - 0.01), (0.3, 0.6, 0.02)),
        box("board_above", (x, 0.0, board_z + clearance + 0.01), (0.3, 0.6, 0.02)),
        box("side_neg", (x, -0.31, board_z + clearance / 2), (0.3, 0.02, clearance + 0.04)),
        box("side_pos", (x, 0.31, board_z + clearance / 2), (0.3, 0.02, clearance + 0.04)),
    ]
    return boxes + (
        [box("back", (x + 0.16, 0.0, board_z + clearance / 2), (0.02, 0.64, clearance + 0.04))]
        if back
        else []
    )


def start_holding(robot: Robot, world: World, T_world_object: np.ndarray) -> np.ndarray:
    """An arm configuration (7,) holding the product at T_world_object, collision-free."""
    from runner.planning.manipulator_planner import ManipulatorPlanner, Model, Target

    planner = ManipulatorPlanner(robot, world)
    q = robot.full_q(HOME, 0.0, world.held.opening)
    goals = planner.goals(q, T_world_object, Target.OBJECT, planner.active(Model.STANDARD), ())
    return goals[0][robot.index.arm]


def narrow_shelf(robot: Robot) -> Scene:
    """Fig. 4.11 top: top grasp, from in front of a layer too low for a vertical gripper -> gripper pivot.

    The start is the pre-place in front of the layer (as R5 of the chain (4.5)): the gripper turns
    about the grasp point until it is horizontal, then slides the product in with a fixed grasp.
    """
    world = World(robot, [floor(), *shelf(0.88, 0.25, 0.28)], held(pose(*TOP_GRASP)))
    q0 = start_holding(robot, world, pose(0.66, 0.0, 0.26))
    return Scene(world, q0, pose(0.76, 0.0, 0.26))


def lying_to_standing(robot: Robot) -> Scene:
    """Fig. 4.11 middle: product lying front-face down, grasped from above near its top end; placed standing.

    The fixed grasp would need the gripper between the product and the back panel; the vertical
    object pivot turns the product upright under the fingers so a top-down place works.
    """
    T_object_grasp = pose(*TOP_GRASP) @ pose(0, 0, 0, 0, 0, -np.pi / 2)
    world = World(
        robot,
        [
            floor(),
            box("desk", (0.65, 0.0, 0.1), (0.3, 0.6, 0.2)),
            box("wall", (0.81, 0.0, 0.45), (0.02, 0.6, 0.5)),
        ],
        held(T_object_grasp),
    )
    q0 = start_holding(robot, world, pose(0.45, 0.0, 0.55, 0.0, np.pi / 2, 0.0))
    return Scene(world, q0, pose(0.62, 0.0, 0.21))


def easy_place(robot: Robot) -> Scene:
    """Fig. 4.11 (easy): standing product with a top grasp onto an open desk -> standard plan."""
    world = World(
        robot, [floor(), box("desk", (0.6, 0.0, 0.1), (0.3, 0.6, 0.2))], held(pose(*TOP_GRASP))
    )
    q0 = start_holding(robot, world, pose(0.45, 0.25, 0.45))
    return Scene(world, q0, pose(0.6, -0.1, 0.21))
