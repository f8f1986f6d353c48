"""examples/ is its own project root: every YAML there validates, and its copies of the shipped files are exact."""

from __future__ import annotations

from pathlib import Path

import pytest

from runner.config import ConfigLoader
from runner.config.loader import find_root, yaml_files
from runner.registry import SkillRegistry

REPO = Path(__file__).resolve().parents[2]
EXAMPLES = REPO / "examples"
# Config references may not leave their root, so examples/ carries copies of these shipped files.
COPIES = ["cells/urdf/iiwa7_wsg50.urdf", "tasks/pipelines/pick_and_place.yaml",
          *(f"objects/{p}.yaml" for p in ("P_A", "P_B", "cracker_box")),
          *(str(f.relative_to(REPO)) for p in ("P_A", "P_B", "cracker_box")
            for folder in ("textures", "images") for f in sorted((REPO / "objects" / folder / p).iterdir()))]
CELL_HEADER_LINES = 2  # the example cell's note above the shipped cell's text


def test_every_example_yaml_validates_with_examples_as_its_root() -> None:
    """What `shelfbot validate examples` checks: no issue in any file, nothing referenced outside examples/."""
    files = yaml_files([EXAMPLES])
    loader = ConfigLoader(SkillRegistry.default())
    for f in files:
        loader.load(f)
    assert len(files) >= 10 and loader.issues == []
    assert {find_root(f) for f in files} == {EXAMPLES}


@pytest.mark.parametrize("path", COPIES)
def test_the_copied_files_equal_the_shipped_ones(path: str) -> None:
    assert (EXAMPLES / path).read_bytes() == (REPO / path).read_bytes()


def test_the_example_cell_is_the_shipped_cell() -> None:
    lines = (EXAMPLES / "cells" / "action_cube.yaml").read_text().splitlines(keepends=True)
    assert "".join(lines[CELL_HEADER_LINES:]) == (REPO / "cells" / "action_cube.yaml").read_text()


def test_experiment_products_change_only_what_their_experiment_says() -> None:
    """The μ variants differ from their product in the controller's mu alone, never in the sim truth."""
    loader = ConfigLoader(SkillRegistry.default())
    load = lambda name: loader.load(EXAMPLES / "objects" / f"{name}.yaml", "object")  # noqa: E731
    for variant, base, mu in (("P_A_mu_under", "P_A", 0.68 * 0.28), ("cracker_box_mu_over", "cracker_box", 0.85)):
        v, b = load(variant), load(base)
        assert v.sim == b.sim and v.grasps == b.grasps and v.geometry == b.geometry
        assert v.mu == pytest.approx(mu, abs=0.005) and v.mu != b.mu
    lying, standing = load("P_B_lying"), load("P_B")
    assert lying.sim == standing.sim and lying.geometry == standing.geometry and lying.mu == standing.mu
