"""Shared fixtures: the thesis' pad and object (table 3.1) and one LimitSurface per k."""

import math

import pytest

from skills.contact.contact_params import ContactParams
from skills.contact.cor_solver import CorSolver, CorSolverConfig
from skills.contact.limit_surface import LimitSurface

# Noise-free model inversion: the singular thresholds are for sensor noise, not for exact data.
EXACT = CorSolverConfig(torque_eps=1e-12, torque_fraction=0.0, force_eps=1e-12)


@pytest.fixture(scope="session")
def params() -> ContactParams:
    return ContactParams(mu=0.61, beta_A=4.4e5, delta=0.004824, gamma=0.2545, k=4.0)


@pytest.fixture(scope="session")
def surfaces() -> dict[float, LimitSurface]:
    return {k: LimitSurface(k) for k in (2.0, 4.0, math.inf)}


@pytest.fixture(scope="session")
def ls(surfaces) -> LimitSurface:
    return surfaces[4.0]


@pytest.fixture()
def solver(params, ls) -> CorSolver:
    return CorSolver(params, ls, EXACT)
