"""The scene's events: a sleeping product still touches what it rests on, so waking is no news."""

from __future__ import annotations

from pathlib import Path

import pytest

from runner.backends.sim.scene_events import strongest
from runner.backends.sim.sim_backend import SimBackend
from runner.config.loader import ConfigLoader
from runner.registry import SkillRegistry

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def configs():
    loader = ConfigLoader(SkillRegistry())
    cell = loader.load(ROOT / "cells" / "action_cube.yaml", "cell")
    return cell, loader.load(ROOT / "objects" / "P_A.yaml", "object")


def test_a_sleeping_product_touches_its_support_as_it_did_awake(configs) -> None:
    cell, product = configs
    backend = SimBackend.from_cell(cell)
    backend.add_product("pa", product, cell.fixture("pick_tray").T_world_top())
    backend.advance(0.02)
    mj, watch = backend.physics.mj, backend.physics.watch
    awake = set(strongest(mj.touches()))
    assert mj.asleep() == frozenset() and any("pa" in pair for pair in awake)
    backend.advance(0.5)
    assert mj.asleep() == {"pa"} and mj.touches() == []  # MuJoCo solves none of its contacts
    assert watch.update(backend.time(), [], backend.scene, mj, None) == []  # and nothing is news
    assert set(watch._previous) == awake
