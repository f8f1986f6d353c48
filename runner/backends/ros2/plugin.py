"""The backend plugins `ros2` (a cell's ROS 2 drivers over Cyclone DDS, its `ros2:` block) and
`replay` (a ros2 run's bag replayed offline, runner.backends.ros2.replay_backend).

Registered as `ros2 = "runner.backends.ros2.plugin:ros2_backend"` and `replay =
"runner.backends.ros2.plugin:replay_backend"` in the entry-point group "shelfbot.backends"
(and declared built-in in runner.backend_registry).
"""

from __future__ import annotations

import os

from runner.api.robot_model import Robot
from runner.backends.ros2.exceptions import DomainIdError
from runner.backends.ros2.replay_backend import ReplayBackend
from runner.backends.ros2.ros2_backend import Ros2Backend

MAX_DOMAIN_ID = 232  # the largest DDS domain id the port mapping allows
REPLAY_BAG = "SHELFBOT_REPLAY_BAG"  # the environment variable naming the bag `replay` reads


def ros2_backend(cell, seed: int = 0) -> Ros2Backend:
    """A ROS 2 cell over DDS (loopback unless the cell's `ros2.interface` says otherwise).

    cell: a runner.config.cell.CellConfig; seed: unused (a real cell has no noise seed).
    The environment's ROS_DOMAIN_ID, when set, overrides the cell's `ros2.domain_id` (ROS 2's rule).
    """
    cell = with_domain(cell, os.environ.get("ROS_DOMAIN_ID"))
    robot = Robot.from_cell(cell)
    return Ros2Backend(cell, (robot.lower.copy(), robot.upper.copy()))


def replay_backend(cell, seed: int = 0) -> ReplayBackend:
    """A ros2 run's bag replayed offline: the task's estimation and control re-run against it.

    cell: the cell of the recorded run (its `ros2:` topics); seed: unused. The bag is the one
    the environment's SHELFBOT_REPLAY_BAG names (a run's traffic/ folder).
    """
    robot = Robot.from_cell(cell)
    bag = os.environ.get(REPLAY_BAG) or None
    return ReplayBackend(cell, (robot.lower.copy(), robot.upper.copy()), bag)


def with_domain(cell, domain_id: str | int | None):
    """`cell` with its `ros2.domain_id` replaced by `domain_id` (unchanged when None or "");
    DomainIdError unless it is a whole number 0..232."""
    if domain_id is None or domain_id == "":
        return cell
    text = str(domain_id).strip()
    if not text.isdigit() or int(text) > MAX_DOMAIN_ID:
        raise DomainIdError(text)
    ros2 = cell.ros2.model_copy(update={"domain_id": int(text)})
    return cell.model_copy(update={"ros2": ros2})
