"""The scene's events: a sleeping product still touches what it rests on, so waking is no news."""

from __future__ import annotations

from pathlib import Path

from runner.backends.sim.scene_events import strongest
from runner.backends.sim.sim_backend import SimBackend

ROOT = Path(__file__).resolve().parents[2]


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
