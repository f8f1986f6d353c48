"""The configuration a skill reads, as the contract exposes it: the loaded models of a cell, a
product, a task and its jobs, the pydantic base of a skill's `Params`, YAML with positions.

Re-exports of runner.config (the engine's loader); a skill imports them from here.
"""

from runner.config.cell import CameraConfig, CellConfig
from runner.config.exceptions import ConfigError
from runner.config.fixture import Box
from runner.config.object import Grasp, ObjectConfig, PreGrasp
from runner.config.product_box import PLACE_HOVER
from runner.config.ros2 import Ros2Config
from runner.config.task import Job, PlaceTarget, TaskConfig
from runner.config.types import Name, Pose, PositiveFloat, StrictModel
from runner.config.yaml_source import YamlSource, read_yaml

__all__ = [
    "Box",
    "CameraConfig",
    "CellConfig",
    "ConfigError",
    "Grasp",
    "ObjectConfig",
    "PreGrasp",
    "Ros2Config",
    "Job",
    "Name",
    "PlaceTarget",
    "TaskConfig",
    "PLACE_HOVER",
    "Pose",
    "PositiveFloat",
    "StrictModel",
    "YamlSource",
    "read_yaml",
]
