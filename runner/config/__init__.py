"""The config language: pydantic models of object, cell, pipeline and task, and their loading."""

from runner.config.cell import CellConfig
from runner.config.exceptions import ConfigError, ConfigIssue
from runner.config.fixture import Box, Shelf
from runner.config.loader import ConfigLoader, LoadedTask, find_root, yaml_files
from runner.config.object import ObjectConfig
from runner.config.pipeline import PipelineConfig
from runner.config.task import TaskConfig
from runner.config.types import Pose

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
