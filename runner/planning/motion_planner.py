"""OMPL joint-space planning (RRTConnect by default) with path simplification, reproducible per seed.

A request's outcome must depend on its seed only, never on machine load: OMPL's `solve(time)` and
`simplifySolution(time)` stop on the wall clock, so the same seed gave other paths (or a timeout)
on a busy machine. Here the search stops after a fixed number of planner iterations (termination
checks) and the path is shortened by a fixed number of deterministic PathSimplifier passes; OMPL's
global seed is reset before each request so every sampler it creates draws the same numbers.
`time_limit` stays as a guard against a hung search only: with the default budget it does not bind.

Every goal roots a tree from the start of the search: the planner searches from the goals to the
start. OMPL roots every start state at once but draws goal states lazily (RRTConnect a new one only
while its goal tree has twice as many nodes as goals drawn), so a first IK goal in a pocket kept
the others out for good (crackers' R4 to the left shelf's bottom). First the nearest goal is
searched alone for a small share of the budget (most requests are easy, and from all goals at
once the search spreads over far ones); then all goals. The goal that connects first need not be
the nearest (often the flipped elbow): when the path is a detour (over twice the nearest goal's
straight distance), a share of the budget then searches again from the goals nearer to the start
than the path's length, and the shortest path is kept.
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
    the virtual joint's speed limit in a gripper pivot [rad/s] (None: the robot's, PIVOT_SPEED),
    the tree step `range` [rad] and the budget's `nearest` and `shortening` shares [1].

    The request settings inside the planner: a task's `planner:` (config PlannerConfig, the edge)
    becomes one through `from_config`, the only conversion; check_step, simplify_passes, range,
    nearest and shortening are the engine's own; the others default to a task's defaults.
    """

    planner: str = _TASK_DEFAULT.planner
    iterations: int = _TASK_DEFAULT.iterations
    time_limit: float = _TASK_DEFAULT.time_limit
    check_step: float = 0.02
    simplify_passes: int = 2
    # The tree planners' step [rad]. OMPL's default, a fifth of the space's extent, is 2.8 rad on
    # the iiwa: most steps end in a collision inside a shelf (bench_planning_peers: BKPIECE1
    # solved the R4 queries at 0.5 and 1.0 rad alike, the paths 2.2 vs 4.8 rad long).
    range: float = 0.5
    # The share of `iterations` for the nearest goal searched alone first: an easy R4 took 750
    # iterations from all goals to a far one (11 rad), 19 from its nearest goal (1.6 rad).
    nearest: float = 0.1
    # The share of `iterations` for the searches from goals nearer than the first path's length.
    shortening: float = 0.5
    # Shorten only a detour: a path longer than `detour` times the nearest goal's straight joint
    # distance from the start (a bound no path beats). On the R4 queries of bench_planning_peers
    # (recorded and fresh) the first paths ran 1.0-1.9 times it or 2.0-3.7 times it: below, the
    # searches gained 0-0.5 rad (median 0) for up to 350 iterations; above, 0.6-2.4 rad in 5 of 6.
    detour: float = 2.0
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


def _planner(name: str, si: ob.SpaceInformation, step: float):
    """Planner instance by OMPL class name, its tree step `step` [rad] where it has one."""
    if name not in PLANNERS:
        raise UnknownPlannerError(name, PLANNERS)
    planner = getattr(og, name)(si)
    if hasattr(planner, "setRange"):
        planner.setRange(step)
    return planner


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


def _length(path: np.ndarray) -> float:
    """Joint-space length of a path [n, dim] [rad]."""
    return float(np.linalg.norm(np.diff(path, axis=0), axis=1).sum())


def _space_information(
    valid: Callable[[np.ndarray], bool], lower: np.ndarray, upper: np.ndarray, step: float
) -> ob.SpaceInformation:
    """The bounded joint space with the memoised validity test, checked every `step` [rad]."""
    space = _space(lower, upper)
    si = ob.SpaceInformation(space)
    si.setStateValidityChecker(ValidityMemo(valid, len(lower)))
    si.setStateValidityCheckingResolution(step / max(space.getMaximumExtent(), 1e-9))
    si.setup()
    return si


def rooted_search(
    si: ob.SpaceInformation,
    start: np.ndarray,
    roots: Sequence[np.ndarray],
    settings: PlannerSettings,
    stop: Callable[[], bool],
) -> np.ndarray | None:
    """Simplified path [n, dim] start -> a root, searched from all roots at once; None if `stop`."""
    space = si.getStateSpace()
    problem = ob.ProblemDefinition(si)
    for q in roots:
        problem.addStartState(_state(space, q))
    problem.setGoalState(_state(space, start))
    planner = _planner(settings.planner, si, settings.range)
    planner.setProblemDefinition(problem)
    planner.setup()
    planner.solve(ob.PlannerTerminationCondition(stop))
    if not problem.hasExactSolution():
        return None
    path = problem.getSolutionPath()
    simplify(og.PathSimplifier(si), path, settings.simplify_passes)
    return _path_array(path, len(start))[::-1].copy()


def nearer_goals(start: np.ndarray, goals: Sequence[np.ndarray], path: np.ndarray) -> list:
    """The goals other than the path's end that are nearer to `start` than the path is long."""
    length = _length(path)
    return [
        q for q in goals if np.linalg.norm(q - start) < length and not np.array_equal(q, path[-1])
    ]


def _nearest(start: np.ndarray, goals: Sequence[np.ndarray]) -> np.ndarray:
    """The goal nearest to `start` in joint space (the first of equals)."""
    return min(goals, key=lambda q: float(np.linalg.norm(q - start)))


def _share(settings: PlannerSettings, fraction: float) -> IterationBudget:
    """A budget of `fraction` of the search's iterations, under the same time limit."""
    return IterationBudget(int(fraction * settings.iterations), settings.time_limit)


def is_detour(
    start: np.ndarray, goals: Sequence[np.ndarray], path: np.ndarray, detour: float
) -> bool:
    """Whether the path is longer than `detour` [1] times the nearest goal's distance [rad]."""
    return _length(path) > detour * float(np.linalg.norm(_nearest(start, goals) - start))


def shortened(
    si: ob.SpaceInformation,
    start: np.ndarray,
    goals: Sequence[np.ndarray],
    path: np.ndarray,
    settings: PlannerSettings,
    budget: IterationBudget,
) -> np.ndarray:
    """The shortest of `path` and, when it is a detour, the paths found to nearer goals within
    the shortening share."""
    if not is_detour(start, goals, path, settings.detour):
        return path
    share = _share(settings, settings.shortening)
    roots = nearer_goals(start, goals, path)
    while roots and share.left > 0 and budget.left > 0:
        other = rooted_search(si, start, roots, settings, lambda: share() or budget())
        if other is None:
            return path
        if _length(other) < _length(path):
            path = other
        roots = [q for q in nearer_goals(start, roots, path) if not np.array_equal(q, other[-1])]
    return path


def nearest_first(
    si: ob.SpaceInformation,
    start: np.ndarray,
    goals: Sequence[np.ndarray],
    settings: PlannerSettings,
    budget: IterationBudget,
) -> np.ndarray | None:
    """Path [n, dim] to the goal nearest to `start` searched alone for the nearest share, or None."""
    share = _share(settings, settings.nearest)
    if share.left <= 0 or not goals:
        return None
    return rooted_search(si, start, [_nearest(start, goals)], settings, lambda: budget() or share())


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
    si = _space_information(valid, lower, upper, settings.check_step)
    budget = IterationBudget(settings.iterations, settings.time_limit)
    path = nearest_first(si, start, goals, settings, budget)
    if path is None:
        path = rooted_search(si, start, goals, settings, budget)
    if path is None:
        raise NoPathError(
            settings.planner, settings.iterations, budget.timed_out, settings.time_limit
        )
    return shortened(si, start, goals, path, settings, budget)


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
