"""The after-servo check and local re-plan (runner.execution.local_replan): CPU time per call.

Plans the shipped task's crackers job (left of the tray, a front grasp) once at its rough pose,
then for each yaw the product may stand off it, the servoed configuration (the pre-grasp at the
corrected pose, solved from R1's end) and the continuation from there, medians over runs of the
process CPU time (the machine's other load does not count). At 0° the plan is kept (the check
alone); at −3.4° the planned lift is lost and the re-plan finds another arm configuration.

    python bench/bench_local_replan.py [--runs 5] [--yaw -0.06 0.0]
"""

from __future__ import annotations

import argparse
import dataclasses
import statistics
import time
from pathlib import Path

import numpy as np

from runner.config import ConfigLoader
from runner.execution.after_servo import pipeline_speeds
from runner.execution.corrected_moves import CorrectedJob
from runner.execution.local_replan import continuation, plan_request
from runner.planning.cell_scene import (
    T_base_world,
    approach_opening,
    fixture_boxes,
    held_object,
    resting_box,
    stock_boxes,
)
from runner.planning.ik import solve_ik
from runner.planning.motion_planner import PlannerSettings
from runner.planning.task_planner import plan_task
from runner.registry import SkillRegistry
from runner.robot import Robot, rot_z
from runner.world import World

ROOT = Path(__file__).resolve().parent.parent
JOB = "crackers_left_bottom"


def planned():
    """The shipped task cut to the crackers job, and its plan."""
    loaded = ConfigLoader(SkillRegistry.default()).load_task(ROOT / "tasks" / "refill.yaml")
    task = loaded.task.model_copy(update={"jobs": [j for j in loaded.task.jobs if j.name == JOB]})
    loaded = dataclasses.replace(loaded, task=task)
    return loaded, plan_task(loaded.task, loaded.products, loaded.cell)


def servoed(loaded, plan, yaw: float) -> tuple[CorrectedJob, np.ndarray]:
    """The re-plan's job with the product `yaw` [rad] off, and the servoed arm configuration."""
    cell, job, attempt = loaded.cell, loaded.task.jobs[0], plan.jobs[0].chosen
    product = loaded.products[job.product]
    grasp, robot = product.grasp(attempt.grasp), Robot.from_cell(cell)
    T_object = T_base_world(cell) @ job.pick.matrix() @ rot_z(yaw)
    held = held_object(product, grasp)
    obstacles = fixture_boxes(cell) + stock_boxes(cell, loaded.task.stock, loaded.products)
    worlds = {
        "free": World(robot, [*obstacles, resting_box(product, T_object)]),
        "holding": World(robot, obstacles, held),
    }
    planner = loaded.task.planner
    corrected = CorrectedJob(
        robot,
        worlds,
        grasp,
        approach_opening(product, grasp, cell),
        held.opening,
        planner.lift_height,
        pipeline_speeds(loaded.pipeline.flat_stages),
        planner.pose_uncertainty.joint_margin,
        PlannerSettings.from_config(planner),
    )
    q_r1 = robot.full_q(plan_request(attempt, "R1").segments[-1].q_end)
    T_pregrasp = T_object @ grasp.pregrasp.pose.matrix()
    q = solve_ik(robot, robot.grasp_frame, T_pregrasp, q_r1, robot.index.arm)
    return corrected, q[robot.index.arm]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--yaw", type=float, nargs="+", default=[0.0, -0.06])
    args = parser.parse_args()
    loaded, plan = planned()
    for yaw in args.yaw:
        job, q = servoed(loaded, plan, yaw)
        times, result = [], None
        for _ in range(args.runs):
            started = time.process_time()
            result = continuation(job, plan.jobs[0].chosen, q)
            times.append(time.process_time() - started)
        print(
            f"yaw {yaw:+.3f} rad: median {statistics.median(times):.3f} s CPU over {args.runs} "
            f"runs; {result.summary()}"
        )


if __name__ == "__main__":
    main()
