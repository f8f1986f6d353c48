"""Shared inputs of the campaign tests: the shipped task and its one-job cut, loaded once."""

from __future__ import annotations

from pathlib import Path

import pytest

from runner.config import ConfigLoader, LoadedTask
from runner.registry import SkillRegistry

ROOT = Path(__file__).resolve().parents[2]
ONE_JOB = Path(__file__).resolve().parent / "one_job.yaml"


@pytest.fixture(scope="session")
def shipped() -> LoadedTask:
    return ConfigLoader(SkillRegistry.default()).load_task(ROOT / "tasks" / "refill.yaml")


@pytest.fixture(scope="session")
def one_job() -> LoadedTask:
    return ConfigLoader(SkillRegistry.default()).load_task(ONE_JOB)
