"""The config language: pydantic models of object, cell, pipeline and task, and their loading.

The names below are imported on first use (PEP 562), so that importing one light module of the
package (yaml_limits for the CLI's option defaults) does not load the URDF checks and Pinocchio.
"""

from __future__ import annotations

from importlib import import_module
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from runner.config.cell import CellConfig
    from runner.config.exceptions import ConfigError, ConfigIssue
    from runner.config.fixture import Box, Shelf
    from runner.config.loader import ConfigLoader, LoadedTask, find_root, yaml_files
    from runner.config.object import ObjectConfig
    from runner.config.pipeline import PipelineConfig
    from runner.config.task import TaskConfig
    from runner.config.types import Pose

_HOMES = {
    "Box": "fixture",
    "CellConfig": "cell",
    "ConfigError": "exceptions",
    "ConfigIssue": "exceptions",
    "ConfigLoader": "loader",
    "LoadedTask": "loader",
    "ObjectConfig": "object",
    "PipelineConfig": "pipeline",
    "Pose": "types",
    "Shelf": "fixture",
    "TaskConfig": "task",
    "find_root": "loader",
    "yaml_files": "loader",
}
__all__ = [
    "Box",
    "CellConfig",
    "ConfigError",
    "ConfigIssue",
    "ConfigLoader",
    "LoadedTask",
    "ObjectConfig",
    "PipelineConfig",
    "Pose",
    "Shelf",
    "TaskConfig",
    "find_root",
    "yaml_files",
]


def __getattr__(name: str) -> Any:
    if name not in _HOMES:
        raise AttributeError(f"module 'runner.config' has no attribute {name!r}")
    return getattr(import_module(f"runner.config.{_HOMES[name]}"), name)
