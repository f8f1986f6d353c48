"""Shared fixtures of the backend tests: a resin block like the thesis' (table 3.1) in a still hand,
and the shipped action cube with P_A."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from runner.backends.sim.object_truth import ObjectTruth
from runner.config.loader import ConfigLoader
from runner.registry import SkillRegistry

ROOT = Path(__file__).resolve().parents[2]

# Grasp frame with the pad plane vertical: x_G horizontal (approach), y_G up, z_G horizontal.
R_WORLD_GRASP_VERTICAL_PLANE = np.column_stack([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])


@pytest.fixture
def block() -> ObjectTruth:
    """0.1 kg block gripped 3 cm from its CoM (gravity torque 0.029 N m), mu 0.61, beta_A 4.4e5."""
    return ObjectTruth(
        mass=0.1,
        inertia=1.1e-3,
        com=(0.03, 0.0),
        mu=0.61,
        beta_A=4.4e5,
        face_min=(-0.05, -0.05),
        face_max=(0.08, 0.05),
        thickness=0.05,
    )


@pytest.fixture(scope="session")
def configs():
    """(cell, product): cells/action_cube.yaml and objects/P_A.yaml as loaded by a run."""
    loader = ConfigLoader(SkillRegistry())
    cell = loader.load(ROOT / "cells" / "action_cube.yaml", "cell")
    product = loader.load(ROOT / "objects" / "P_A.yaml", "object")
    if cell is None or product is None:
        raise ValueError(f"the shipped cell or P_A does not load: {loader.issues}")
    return cell, product
