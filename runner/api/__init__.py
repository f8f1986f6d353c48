"""The public contract skills and backends import, and nothing else of the runner.

- `runner.api.backend`       the `Backend` protocol (with its lifecycle), `BackendFactory`, `RubRig`
- `runner.api.observations`  the typed observations a backend returns
- `runner.api.exceptions`    the errors a backend raises
- `runner.api.robot_spec`    `RobotSpec`: the arm, fingers, frames and pad the cell describes
- `runner.api.ground_truth`  `GroundTruth`: the optional capability of a simulator to report its truth
"""

from runner.api.backend import Backend, BackendFactory, RubbingBackend, RubRig, SceneBackend
from runner.api.exceptions import BackendConnectionError, BackendError, CommandError, UnknownFrameError
from runner.api.ground_truth import GroundTruth, TrueRest, ground_truth_of
from runner.api.robot_spec import RobotSpec
from runner.api.observations import (FINGERS, BackendEvent, BackendFault, FingerWrench, GripperState, Intrinsics,
                                     JointState, RGBDImage, WristWrench, pad_wrench_on_object)

__all__ = [
    "Backend", "BackendFactory", "RubbingBackend", "RubRig", "SceneBackend",
    "BackendConnectionError", "BackendError", "CommandError", "UnknownFrameError",
    "FINGERS", "BackendEvent", "BackendFault", "FingerWrench", "GripperState", "Intrinsics", "JointState",
    "RGBDImage", "WristWrench", "pad_wrench_on_object", "RobotSpec",
    "GroundTruth", "TrueRest", "ground_truth_of",
]
