"""The example tasks live in the main project: every YAML under examples/ validates against the shipped files."""

from __future__ import annotations

from pathlib import Path

import pytest

from runner.config import ConfigLoader
from runner.config.loader import find_root, yaml_files
from runner.registry import SkillRegistry

REPO = Path(__file__).resolve().parents[2]
EXAMPLES = REPO / "examples"


def test_every_example_yaml_validates_and_shares_the_repo_root() -> None:
    """What `shelfbot validate examples` checks; the shipped cell, pipeline and products are used, not copied."""
    files = yaml_files([EXAMPLES])
    loader = ConfigLoader(SkillRegistry.default())
    for f in files:
        loader.load(f)
    assert len(files) >= 10 and loader.issues == []
    assert {find_root(f) for f in files} == {REPO}
    assert not (EXAMPLES / "cells").exists()


def test_experiment_products_change_only_what_their_experiment_says() -> None:
    """The μ variants differ from their product in the controller's mu alone, never in the sim truth."""
    loader = ConfigLoader(SkillRegistry.default())

    def load(name: str):
        local = EXAMPLES / "objects" / f"{name}.yaml"
        return loader.load(local if local.exists() else REPO / "objects" / f"{name}.yaml", "object")

    for variant, base, mu in (
        ("P_A_mu_under", "P_A", 0.68 * 0.28),
        ("cracker_box_mu_over", "cracker_box", 0.85),
    ):
        v, b = load(variant), load(base)
        assert v.sim == b.sim and v.grasps == b.grasps and v.geometry == b.geometry
        assert v.mu == pytest.approx(mu, abs=0.005) and v.mu != b.mu
    lying, standing = load("P_B_lying"), load("P_B")
    assert (
        lying.sim == standing.sim
        and lying.geometry == standing.geometry
        and lying.mu == standing.mu
    )
