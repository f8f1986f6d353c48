"""The public contract skills and backends import."""

from runner.api.robot_spec import RobotSpec

__all__ = ["RobotSpec"]
