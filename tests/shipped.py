"""The shipped cell (cells/action_cube.yaml) as tests use it: loaded and validated like `run` loads it."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

from runner.api import RobotSpec
from runner.config import CellConfig, ConfigLoader
from runner.registry import SkillRegistry
from runner.robot import Robot

ROOT = Path(__file__).resolve().parent.parent
SHIPPED_CELL = ROOT / "cells" / "action_cube.yaml"
SHIPPED_URDF = ROOT / "cells" / "urdf" / "iiwa7_wsg50.urdf"


@lru_cache(maxsize=1)
def shipped_cell() -> CellConfig:
    """The shipped cell, validated; ValueError naming its issues when it does not load."""
    loader = ConfigLoader(SkillRegistry())
    cell = loader.load(SHIPPED_CELL, "cell")
    if cell is None:
        raise ValueError(f"{SHIPPED_CELL} does not load: {loader.issues}")
    return cell


def shipped_spec() -> RobotSpec:
    """The shipped cell's robot spec."""
    return RobotSpec.from_cell(shipped_cell())


def shipped_robot() -> Robot:
    """The shipped cell's robot (r_s and r_v)."""
    return Robot.load(shipped_spec())
