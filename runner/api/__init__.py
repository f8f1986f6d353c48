"""The public contract skills and backends import, and nothing else of the runner.

- `runner.api.backend`       the `Backend` protocol (with its lifecycle), `BackendFactory`, `RubRig`
- `runner.api.observations`  the typed observations a backend returns
- `runner.api.exceptions`    the errors of the contract (and `ShelfbotError`, the root of all)
- `runner.api.skill`         the skill roles (`StageSkill`, `MotionPlanningSkill`, `ToolSkill`),
                             `@skill`, `SkillDeclaration`, `StageResult`
- `runner.api.stage`         the `StageContext` a stage skill runs in
- `runner.api.robot_spec`    `RobotSpec`: the arm, fingers, frames and pad the cell describes
- `runner.api.ground_truth`  `GroundTruth`: the optional capability of a simulator to report its truth
- facades of engine services a skill may use (imported on their own, they load the engine):
  `runner.api.config` (config models, YAML), `runner.api.motion` (references, interpolated
  moves, reconnection), `runner.api.planning` (Algorithm 1's planners and timing),
  `runner.api.robot_model` (the Pinocchio model), `runner.api.failures` (named job failures)
"""

from runner.api.backend import Backend, BackendFactory, RubbingBackend, RubRig, SceneBackend
from runner.api.exceptions import (
    BackendConnectionError,
    BackendError,
    CommandError,
    StageResultError,
    UnknownFrameError,
)
from runner.api.ground_truth import GroundTruth, TrueRest, ground_truth_of
from runner.api.observations import (
    FINGERS,
    BackendEvent,
    BackendFault,
    FingerWrench,
    GripperState,
    Intrinsics,
    JointState,
    RGBDImage,
    WristWrench,
    pad_wrench_on_object,
)
from runner.api.robot_spec import RobotSpec
from runner.api.skill import (
    ROLES,
    Calibration,
    MotionPlanningSkill,
    Role,
    SkillDeclaration,
    StageResult,
    StageSkill,
    ToolSkill,
    skill,
)
from runner.api.stage import StageContext
from runner.exceptions import ShelfbotError
from runner.strict_json import Undefined

__all__ = [
    "Backend",
    "BackendFactory",
    "RubbingBackend",
    "RubRig",
    "SceneBackend",
    "BackendConnectionError",
    "BackendError",
    "CommandError",
    "StageResultError",
    "UnknownFrameError",
    "ShelfbotError",
    "Undefined",
    "FINGERS",
    "BackendEvent",
    "BackendFault",
    "FingerWrench",
    "GripperState",
    "Intrinsics",
    "JointState",
    "RGBDImage",
    "WristWrench",
    "pad_wrench_on_object",
    "ROLES",
    "Calibration",
    "MotionPlanningSkill",
    "Role",
    "SkillDeclaration",
    "StageResult",
    "StageSkill",
    "ToolSkill",
    "skill",
    "StageContext",
    "RobotSpec",
    "GroundTruth",
    "TrueRest",
    "ground_truth_of",
]
