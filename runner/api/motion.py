"""Motions a stage skill builds and streams through its StageContext: joint set-points and
references, timed joint paths of planned requests, interpolated grasp-frame moves (4.8), the
exponential reconnection (4.9), the grasp-controller slot's interface and the modalities.

Re-exports of the engine's runner.execution and runner.planning; a skill imports them from here.
"""

from runner.config.product_box import product_size
from runner.execution.grasp_controller import GraspController, GraspSample
from runner.execution.joint_reference import CommandState, PlannedPath, Reference, spline_state
from runner.execution.reconnection import ExponentialReconnection
from runner.execution.timed_cartesian_move import (
    InterpolationError,
    JointMove,
    interpolated_move,
)
from runner.planning.cell_scene import T_base_world
from runner.planning.retreat import retreat_direction
from runner.planning.segment import PIVOTING, SLIPPING_AVOIDANCE

__all__ = [
    "InterpolationError",
    "JointMove",
    "interpolated_move",
    "GraspController",
    "GraspSample",
    "CommandState",
    "PlannedPath",
    "Reference",
    "spline_state",
    "ExponentialReconnection",
    "T_base_world",
    "product_size",
    "retreat_direction",
    "PIVOTING",
    "SLIPPING_AVOIDANCE",
]
