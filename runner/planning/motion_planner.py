"""OMPL joint-space planning (RRTConnect by default) with path simplification."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Sequence

import numpy as np
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou

from runner.planning.exceptions import NoPathError, UnknownPlannerError

PLANNERS = ("RRTConnect", "RRT", "RRTstar", "PRM", "PRMstar", "KPIECE1", "BKPIECE1", "LBKPIECE1",
            "BITstar", "AORRTC", "FMT", "BFMT", "InformedRRTstar", "SORRTstar")


@dataclass(frozen=True)
class PlannerSettings:
    """OMPL planner name, time limit [s], validity-check step [rad], simplification budget [s]."""

    planner: str = "RRTConnect"
    time_limit: float = 1.0
    check_step: float = 0.02
    simplify_time: float = 0.05
    seed: int = 0


def _silence_ompl() -> None:
    """OMPL prints its progress on stderr; we report outcomes ourselves."""
    ou.setLogLevel(ou.LogLevel.LOG_NONE)


def _space(lower: np.ndarray, upper: np.ndarray) -> ob.RealVectorStateSpace:
    """Box-bounded real vector space of the active joints."""
    space = ob.RealVectorStateSpace(len(lower))
    bounds = ob.RealVectorBounds(len(lower))
    for i, (lo, hi) in enumerate(zip(lower, upper)):
        bounds.setLow(i, float(lo))
        bounds.setHigh(i, float(hi))
    space.setBounds(bounds)
    return space


def _state(space: ob.RealVectorStateSpace, values: np.ndarray):
    """An OMPL state holding `values`."""
    state = space.allocState()
    for i, v in enumerate(values):
        state[i] = float(v)
    return state


def _planner(name: str, si: ob.SpaceInformation):
    """Planner instance by OMPL class name."""
    if name not in PLANNERS:
        raise UnknownPlannerError(name, PLANNERS)
    return getattr(og, name)(si)


def _path_array(path: og.PathGeometric, dim: int) -> np.ndarray:
    """Waypoints of an OMPL path as an array [n, dim]."""
    return np.array([[path.getState(k)[i] for i in range(dim)] for k in range(path.getStateCount())])


def plan_joint_path(valid: Callable[[np.ndarray], bool], lower: np.ndarray, upper: np.ndarray,
                    start: np.ndarray, goals: Sequence[np.ndarray],
                    settings: PlannerSettings = PlannerSettings()) -> np.ndarray:
    """Collision-free joint path [n, dim] from start to one of the goals; raises NoPathError."""
    _silence_ompl()
    ou.RNG.setSeed(int(settings.seed) + 1)
    dim = len(start)
    space = _space(lower, upper)
    setup = og.SimpleSetup(space)
    setup.setStateValidityChecker(lambda s: valid(np.array([s[i] for i in range(dim)])))
    si = setup.getSpaceInformation()
    si.setStateValidityCheckingResolution(settings.check_step / max(space.getMaximumExtent(), 1e-9))
    goal = ob.GoalStates(si)
    for q in goals:
        goal.addState(_state(space, q))
    setup.setStartState(_state(space, start))
    setup.setGoal(goal)
    setup.setPlanner(_planner(settings.planner, si))
    status = setup.solve(settings.time_limit)
    if not setup.haveExactSolutionPath():
        raise NoPathError(settings.planner, settings.time_limit)
    if settings.simplify_time > 0:
        setup.simplifySolution(settings.simplify_time)
    return _path_array(setup.getSolutionPath(), dim)


def straight_line_valid(valid: Callable[[np.ndarray], bool], a: np.ndarray, b: np.ndarray, step: float) -> bool:
    """Whether the straight joint-space segment a -> b is valid at samples `step` [rad] apart."""
    n = max(int(np.ceil(np.max(np.abs(b - a)) / step)), 1)
    return all(valid(a + (b - a) * k / n) for k in range(1, n + 1))


def straight_or_planned(valid: Callable[[np.ndarray], bool], lower: np.ndarray, upper: np.ndarray,
                        start: np.ndarray, goals: Sequence[np.ndarray],
                        settings: PlannerSettings = PlannerSettings()) -> np.ndarray:
    """Path [n, dim]: the straight segment to one of the two nearest goals when it is free, else OMPL."""
    for goal in goals[:2]:
        if straight_line_valid(valid, start, goal, settings.check_step):
            return np.array([start, goal])
    return plan_joint_path(valid, lower, upper, start, goals, settings)
