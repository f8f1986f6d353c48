"""Shared fixtures: the shipped cell and products, validated, and the robot model."""

from __future__ import annotations

from pathlib import Path

import pytest

from runner.config.loader import ConfigLoader
from runner.registry import SkillRegistry
from runner.robot import Robot

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def loader() -> ConfigLoader:
    return ConfigLoader(SkillRegistry.default())


@pytest.fixture(scope="session")
def cell(loader):
    cell = loader.load(ROOT / "cells" / "action_cube.yaml", "cell")
    assert cell is not None, loader.issues
    return cell


@pytest.fixture(scope="session")
def robot(cell) -> Robot:
    return Robot.from_cell(cell)


@pytest.fixture(scope="session")
def product(loader):
    """P_A as the loader sees it (paths resolved)."""

    def load(name: str):
        obj = loader.load(ROOT / "objects" / f"{name}.yaml", "object")
        assert obj is not None, loader.issues
        return obj

    return load
