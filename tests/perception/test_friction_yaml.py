"""Calibrated μ and β_A written into a product YAML: the two scalars change, nothing else does."""

from __future__ import annotations

import shutil

from runner.config.loader import ConfigLoader
from runner.config.yaml_source import read_yaml
from runner.registry import SkillRegistry
from skills.friction_yaml import rewrite_friction
from tests.perception.conftest import ROOT


def test_rewrite_changes_only_mu_and_beta_and_keeps_comments(tmp_path):
    path = tmp_path / "P_A.yaml"
    shutil.copy(ROOT / "objects" / "P_A.yaml", path)
    rewrite = rewrite_friction(path, mu=0.6813, beta_A=285118.4)
    old, new = rewrite.old.splitlines(), rewrite.new.splitlines()
    changed = [(a, b) for a, b in zip(old, new) if a != b]
    assert len(old) == len(new) and len(changed) == 2
    assert changed[0][1].startswith("mu: 0.681 ") and changed[1][1].startswith("beta_A: 2.85e+05 ")
    for before, after in changed:  # the comment survives, in its column
        assert after.index("#") == before.index("#") and after.split("#")[1] == before.split("#")[1]
    assert "-mu: 0.68 " in rewrite.diff() and "+mu: 0.681 " in rewrite.diff()
    assert path.read_text() == rewrite.old  # nothing written until asked
    rewrite.write()
    data = read_yaml(path).data
    assert (data["mu"], data["beta_A"]) == (0.681, 285000.0)
    assert (data["sim"]["mu"], data["sim"]["beta_A"]) == (0.7, 2.6e5)  # the truth is untouched


def test_the_calibrated_product_still_validates(tmp_path):
    objects = tmp_path / "objects"
    for part in ("textures/P_A", "images/P_A"):
        shutil.copytree(ROOT / "objects" / part, objects / part)
    shutil.copy(ROOT / "objects" / "P_A.yaml", objects / "P_A.yaml")
    rewrite_friction(objects / "P_A.yaml", mu=0.7123, beta_A=2.6e5).write()
    loader = ConfigLoader(SkillRegistry())
    product = loader.load(objects / "P_A.yaml", "object")
    assert product is not None, loader.issues
    assert (product.mu, product.beta_A) == (0.712, 2.6e5)
