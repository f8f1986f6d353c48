"""Task and grasp planner (4.3): the pipeline's chain of requests for every grasp, then a choice.

The chain is what the pipeline's stages declare (runner.config.plan_request), planned in order
from home, each request from where the one before ended; by default the chain of 4.5, R1..R5:
R1 home -> pre-grasp and R2 -> grasp are standard plans without a held object; R3 lifts with a
fixed grasp (forced slipping avoidance, 4.3); R4 pre-place and R5 place go through the pivot-aware
move (Algorithm 1), a swing of the object in R4 being deferred to R5 (runner.planning.preplace).
Grasp candidates are independent (runner.planning.grasp_chain plans one), so they can be planned
in worker processes.

The transfer moves R1 and R4 keep the task's clearance from the cell (see config Clearance: at
execution they run ~1 cm off the plan while the servo's correction is absorbed); R2, R3 and R5
start or end in contact with the product or its support and are planned with none.
"""

from __future__ import annotations

import multiprocessing
import time
from collections.abc import Callable, Iterator
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from dataclasses import replace

import numpy as np

from runner.config.cell import CellConfig
from runner.config.object import ObjectConfig
from runner.config.task import Job, TaskConfig
from runner.interruption import arm, worker_init
from runner.planning.cell_scene import (
    T_base_world,
    T_world_target,
    fixture_boxes,
    placed_box,
    stock_boxes,
)
from runner.planning.exceptions import (
    UnknownSelectionError,
    WorkerLostError,
)
from runner.planning.grasp_chain import GraspProblem, plan_grasp
from runner.planning.motion_planner import PlannerSettings
from runner.planning.pivot_aware import PivotAwarePlan, registered_pivot_aware
from runner.planning.plan_request import PICK_AND_PLACE_CHAIN, PlanRequest
from runner.planning.progress_line import planned_line, planning_line
from runner.planning.task_plan import GraspAttempt, JobPlan, TaskPlan
from runner.world import Clearance

SELECTIONS = ("first_feasible", "shortest", "fastest")


def choose(
    attempts: list[GraspAttempt], selection: str, required: float = 0.0
) -> GraspAttempt | None:
    """The chosen feasible attempt: the first (4.3), the shortest in joint space, or the fastest;
    among those holding `required` joint margin over the pose spread [rad] when any does."""
    feasible = [a for a in attempts if a.feasible]
    feasible = [a for a in feasible if a.holds(required)] or feasible
    if not feasible:
        return None
    if selection == "first_feasible":
        return feasible[0]
    if selection == "shortest":
        return min(feasible, key=lambda a: a.length)
    if selection == "fastest":
        return min(feasible, key=lambda a: a.duration)
    raise UnknownSelectionError(selection, SELECTIONS)


def _attempts(
    problems: list[GraspProblem], selection: str, pool: ProcessPoolExecutor | None
) -> list[GraspAttempt]:
    """Plan the grasp candidates, inline (for first_feasible stopping at the first success that
    holds the spread margin) or in a pool."""
    if pool is not None:
        try:
            return list(pool.map(plan_grasp, problems))
        except BrokenProcessPool as broken:
            job = problems[0].job.name if problems else "?"
            raise WorkerLostError(job, str(broken) or type(broken).__name__) from None
    out: list[GraspAttempt] = []
    for problem in problems:
        out.append(plan_grasp(problem))
        unchecked = out[-1].feasible and out[-1].spread is None  # no pre-grasp in the chain
        if selection == "first_feasible" and (
            out[-1].holds(problem.spread.joint_margin) or unchecked
        ):
            break
    return out


def grasp_problems(
    task: TaskConfig,
    job: Job,
    product: ObjectConfig,
    cell: CellConfig,
    obstacles: list,
    pivot_aware: PivotAwarePlan,
    requests: tuple[PlanRequest, ...] = PICK_AND_PLACE_CHAIN,
) -> list[GraspProblem]:
    """One problem per grasp of the product, each to plan the chain `requests`."""
    T = T_base_world(cell)
    s = task.planner
    settings = PlannerSettings.from_config(s)
    place = T @ T_world_target(cell, job.place, product)
    clearance = Clearance.from_config(s.clearance)
    return [
        GraspProblem(
            job,
            product,
            grasp,
            cell,
            tuple(obstacles),
            T @ job.pick.matrix(),
            place,
            settings,
            s.attempts,
            s.lift_height,
            s.preplace_offset,
            s.preplace_rise,
            clearance,
            pivot_aware,
            s.pose_uncertainty,
            requests,
        )
        for grasp in product.grasps
    ]


def plan_task(
    task: TaskConfig,
    library: dict[str, ObjectConfig],
    cell: CellConfig,
    *,
    workers: int | None = None,
    pivot_aware: PivotAwarePlan | None = None,
    on_job: Callable[[JobPlan], None] = lambda _: None,
    requests: tuple[PlanRequest, ...] = PICK_AND_PLACE_CHAIN,
    on_start: Callable[[Job], None] = lambda _: None,
) -> TaskPlan:
    """Plan every job of a task in order; products placed by earlier jobs become obstacles.

    pivot_aware: Algorithm 1 for R4/R5; by default the `plan` of the registered pivot-aware skill.
    requests: the chain the pipeline declares (runner.planning.plan_request); by default R1..R5.
    on_job: told of each job as soon as it is planned (what an interruption keeps).
    on_start: told of each job as its planning starts.
    """
    if task.planner.selection not in SELECTIONS:
        raise UnknownSelectionError(task.planner.selection, SELECTIONS)
    started = time.perf_counter()
    workers = task.planner.workers if workers is None else workers
    pivot_aware = pivot_aware or registered_pivot_aware()
    obstacles = fixture_boxes(cell) + stock_boxes(cell, task.stock, library)
    jobs: list[JobPlan] = []
    others = set(multiprocessing.active_children())  # children that are not the pool's workers
    pool = ProcessPoolExecutor(workers, initializer=worker_init) if workers > 1 else None
    try:
        for job in task.jobs:
            on_start(job)
            product = library[job.product]
            jobs.append(plan_job(task, job, product, cell, obstacles, pool, pivot_aware, requests))
            on_job(jobs[-1])
            if jobs[-1].feasible:
                obstacles.append(placed_box(cell, job, library[job.product]))
    except KeyboardInterrupt:
        if pool is not None:
            _abandon(pool, others)
            pool = None
        raise
    finally:
        if pool is not None:
            pool.shutdown()
    return TaskPlan(task.name, tuple(jobs), time.perf_counter() - started)


def _abandon(pool: ProcessPoolExecutor, others: set) -> None:
    """Stop an interrupted pool now: its queued grasps are dropped and its workers end mid-plan."""
    pool.shutdown(wait=False, cancel_futures=True)
    for worker in set(multiprocessing.active_children()) - others:
        worker.terminate()
        worker.join(timeout=5)


def plan_until_interrupted(
    task: TaskConfig,
    library: dict[str, ObjectConfig],
    cell: CellConfig,
    *,
    workers: int | None = None,
    progress: Callable[[str], None] = lambda _: None,
    pivot_aware: PivotAwarePlan | None = None,
    requests: tuple[PlanRequest, ...] = PICK_AND_PLACE_CHAIN,
) -> tuple[TaskPlan, KeyboardInterrupt | None]:
    """plan_task (with `pivot_aware` and `requests`, as there), telling progress of each planned
    job; interrupted, the jobs planned so far too."""
    started = time.perf_counter()
    jobs: list[JobPlan] = []

    def finished(job: JobPlan) -> None:
        jobs.append(job)
        progress(planned_line(job))

    try:
        arm()  # a signal held while the command started stops the planning before it begins
        plan = plan_task(
            task,
            library,
            cell,
            workers=workers,
            on_job=finished,
            on_start=lambda job: progress(planning_line(task, job, library)),
            pivot_aware=pivot_aware,
            requests=requests,
        )
        return plan, None
    except KeyboardInterrupt as interruption:
        return TaskPlan(task.name, tuple(jobs), time.perf_counter() - started), interruption


def plan_job(
    task: TaskConfig,
    job: Job,
    product: ObjectConfig,
    cell: CellConfig,
    obstacles: list,
    pool: ProcessPoolExecutor | None = None,
    pivot_aware: PivotAwarePlan | None = None,
    requests: tuple[PlanRequest, ...] = PICK_AND_PLACE_CHAIN,
) -> JobPlan:
    """All grasp candidates of one job (each planning the chain `requests`), the chosen one."""
    started = time.perf_counter()
    pivot_aware = pivot_aware or registered_pivot_aware()
    problems = grasp_problems(task, job, product, cell, obstacles, pivot_aware, requests)
    attempts = _attempts(problems, task.planner.selection, pool)
    chosen = choose(attempts, task.planner.selection, task.planner.pose_uncertainty.joint_margin)
    return JobPlan(
        job.name,
        product.name,
        chosen.grasp if chosen else None,
        tuple(attempts),
        time.perf_counter() - started,
    )


def replanned_grasps(
    problems: list[GraspProblem], q_start: np.ndarray, T_base_object: np.ndarray, tried: str
) -> Iterator[GraspAttempt]:
    """The 4.5 fallback after the servo: each grasp candidate but `tried`, in the product's order,
    its chain planned from the arm's configuration q_start (n,) [rad] with the product at its
    corrected pose T_base_object (4, 4), base frame; lazily, so the first feasible one ends it."""
    start = tuple(float(v) for v in q_start)
    for problem in problems:
        if problem.grasp.name != tried:
            corrected = replace(problem, T_base_object=T_base_object, start=start)
            yield plan_grasp(corrected)
