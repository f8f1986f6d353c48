"""OMPL joint-space planning (RRTConnect by default) with path simplification, reproducible per seed.

A request's outcome must depend on its seed only, never on machine load: OMPL's `solve(time)` and
`simplifySolution(time)` stop on the wall clock, so the same seed gave other paths (or a timeout)
on a busy machine. Here the search stops after a fixed number of planner iterations (termination
checks) and the path is shortened by a fixed number of deterministic PathSimplifier passes; OMPL's
global seed is reset before each request so every sampler it creates draws the same numbers.
`time_limit` stays as a guard against a hung search only: with the default budget it does not bind.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou

from runner.config.task import PLANNERS, PlannerConfig
from runner.planning.exceptions import NoPathError, UnknownPlannerError
from runner.planning.validity_memo import ValidityMemo

_TASK_DEFAULT = PlannerConfig()  # a task without `planner:` keys: the defaults' one definition


@dataclass(frozen=True)
class PlannerSettings:
    """OMPL planner name, iteration budget, guard time [s], validity-check step [rad], simplifier passes,
    and the virtual joint's speed limit in a gripper pivot [rad/s] (None: the robot's, PIVOT_SPEED).

    The request settings inside the planner: a task's `planner:` (config PlannerConfig, the edge)
    becomes one through `from_config`, the only conversion; check_step and simplify_passes are
    the engine's own; the others default to a task's defaults.
    """

    planner: str = _TASK_DEFAULT.planner
    iterations: int = _TASK_DEFAULT.iterations
    time_limit: float = _TASK_DEFAULT.time_limit
    check_step: float = 0.02
    simplify_passes: int = 2
    seed: int = _TASK_DEFAULT.seed
    pivot_speed: float | None = _TASK_DEFAULT.pivot_speed

    @classmethod
    def from_config(cls, config: PlannerConfig) -> PlannerSettings:
        """The request settings of a task's `planner:` block."""
        return cls(
            planner=config.planner,
            iterations=config.iterations,
            time_limit=config.time_limit,
            seed=config.seed,
            pivot_speed=config.pivot_speed,
        )


class IterationBudget:
    """Termination after `iterations` checks (deterministic), or past `time_limit` [s] as a guard."""

    def __init__(self, iterations: int, time_limit: float) -> None:
        self.iterations, self.left = iterations, iterations
        self.deadline = time.perf_counter() + time_limit
        self.timed_out = False

    def __call__(self) -> bool:
        self.left -= 1
        self.timed_out = self.left > 0 and time.perf_counter() > self.deadline
        return self.left <= 0 or self.timed_out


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
    return np.array(
        [[path.getState(k)[i] for i in range(dim)] for k in range(path.getStateCount())]
    )


def simplify(simplifier: og.PathSimplifier, path: og.PathGeometric, passes: int) -> None:
    """Shorten `path` in place by `passes` rounds of shortcutting and vertex collapsing (no clock).

    ropeShortcutPath tries its shortcuts in a fixed order; reduceVertices, partialShortcutPath and
    collapseCloseVertices with their default step counts (the number of states) draw a fixed number
    of shortcuts from the simplifier's own seeded generator.
    """
    for _ in range(passes):
        changed = simplifier.ropeShortcutPath(path)
        changed = simplifier.reduceVertices(path) or changed
        changed = simplifier.partialShortcutPath(path) or changed
        changed = simplifier.collapseCloseVertices(path) or changed
        if not changed:
            return


def plan_joint_path(
    valid: Callable[[np.ndarray], bool],
    lower: np.ndarray,
    upper: np.ndarray,
    start: np.ndarray,
    goals: Sequence[np.ndarray],
    settings: PlannerSettings = PlannerSettings(),
) -> np.ndarray:
    """Collision-free joint path [n, dim] from start to one of the goals; raises NoPathError."""
    _silence_ompl()
    ou.RNG.setSeed(int(settings.seed) + 1)
    dim = len(start)
    space = _space(lower, upper)
    si = ob.SpaceInformation(space)
    si.setStateValidityChecker(ValidityMemo(valid, dim))
    si.setStateValidityCheckingResolution(settings.check_step / max(space.getMaximumExtent(), 1e-9))
    si.setup()
    problem = ob.ProblemDefinition(si)
    goal = ob.GoalStates(si)
    for q in goals:
        goal.addState(_state(space, q))
    problem.addStartState(_state(space, start))
    problem.setGoal(goal)
    planner = _planner(settings.planner, si)
    planner.setProblemDefinition(problem)
    planner.setup()
    budget = IterationBudget(settings.iterations, settings.time_limit)
    planner.solve(ob.PlannerTerminationCondition(budget))
    if not problem.hasExactSolution():
        raise NoPathError(
            settings.planner, settings.iterations, budget.timed_out, settings.time_limit
        )
    path = problem.getSolutionPath()
    simplify(og.PathSimplifier(si), path, settings.simplify_passes)
    return _path_array(path, dim)


def straight_line_valid(
    valid: Callable[[np.ndarray], bool], a: np.ndarray, b: np.ndarray, step: float
) -> bool:
    """Whether the straight joint-space segment a -> b is valid at samples `step` [rad] apart."""
    n = max(int(np.ceil(np.max(np.abs(b - a)) / step)), 1)
    return all(valid(a + (b - a) * k / n) for k in range(1, n + 1))


def straight_or_planned(
    valid: Callable[[np.ndarray], bool],
    lower: np.ndarray,
    upper: np.ndarray,
    start: np.ndarray,
    goals: Sequence[np.ndarray],
    settings: PlannerSettings = PlannerSettings(),
) -> np.ndarray:
    """Path [n, dim]: the straight segment to one of the two nearest goals when it is free, else OMPL."""
    for goal in goals[:2]:
        if straight_line_valid(valid, start, goal, settings.check_step):
            return np.array([start, goal])
    return plan_joint_path(valid, lower, upper, start, goals, settings)
