"""The local re-plan after the servo (issue 12): crackers on the left of the tray, a front grasp,
and P_A on the right of it (pa_right_bottom), the job whose planned lift a turn loses.

Planned at the rough pose, P_A's chosen chain holds its joints near their limits; with the
product turned 7° (past the ±5° the planner's spread checks), the servo's correction pushes the
approach or lift over one. The re-plan must find that before anything moves and give an
approach, lift and R4 that hold (real plan, real IK, real collision worlds).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from runner.backends.sim.plugin import simulated_cell
from runner.config.types import Pose
from runner.execution.after_servo import fallback, pipeline_speeds
from runner.execution.corrected_moves import CorrectedJob, moves, reconnection_holds
from runner.execution.execution_trace import ExecutionTrace
from runner.execution.job_executor import JobExecutor
from runner.execution.job_sequence import job_obstacles
from runner.execution.local_replan import continuation, onto_r4, plan_request
from runner.execution.product_stager import ProductStager
from runner.execution.timed_cartesian_move import interpolated_move
from runner.planning.cell_scene import (
    APPROACH_MARGIN,
    T_base_world,
    finger_opening,
    fixture_boxes,
    held_object,
    resting_box,
    stock_boxes,
)
from runner.planning.ik import solve_ik
from runner.planning.motion_planner import PlannerSettings
from runner.planning.pivot_aware import registered_pivot_aware
from runner.planning.task_planner import grasp_problems, plan_task, replanned_grasps
from runner.robot import Robot
from runner.world import World
from tests.execution.conftest import execute, variant, with_product

JOB = "crackers_left_bottom"
OFF = Pose(xyz=[0.0022, 0.0002, 0.0], rpy=[0.0, 0.0, -0.06])  # −3.4°: the servo corrects it
# Found by search, not tuned (each shipped job planned at its rough pose, then a grid of x and y
# at -2, 0, +2 cm and yaw -15..15 deg in 1 deg steps, asking whether the planned approach or lift
# is lost): under the all-goals search with the shortening share (runner.planning.motion_planner)
# the crackers' and P_B's chains lose nothing on the grid, tea_right_top's at +10..+13 deg (its
# pre-grasp has no IK past that), pa_right_bottom's at every x, y from +4..+7 deg to +9..+12 deg
# (at x = y = 0: +5 to +11 deg). 7 deg: inside that band at every grid x, y.
PA_JOB = "pa_right_bottom"
TURNED = Pose(xyz=[0.0, 0.0, 0.0], rpy=[0.0, 0.0, 0.122])  # +7°: the planned approach/lift fails


def standing_off(shipped, name: str, off: Pose):
    """The job `name` standing `off` away from its rough pose, planned at the rough pose."""
    loaded = variant(shipped, name, skip=("push",))
    job = loaded.task.jobs[0].model_copy(update={"sim_offset": off})
    loaded = dataclasses.replace(loaded, task=loaded.task.model_copy(update={"jobs": [job]}))
    return loaded, plan_task(loaded.task, loaded.products, loaded.cell)


@pytest.fixture(scope="module")
def crackers(shipped):
    """The crackers job standing OFF away from its rough pose, planned at the rough pose."""
    return standing_off(shipped, JOB, OFF)


@pytest.fixture(scope="module")
def turned(shipped):
    """P_A's job turned TURNED away from its rough pose, planned at the rough pose."""
    return standing_off(shipped, PA_JOB, TURNED)


def corrected(loaded, plan, T_rough_true: np.ndarray) -> tuple[CorrectedJob, np.ndarray]:
    """The re-plan's job built as the executor builds its worlds, and the servoed configuration:
    the chosen grasp's pre-grasp at the product's pose T_rough_true off, solved from R1's end."""
    cell, job = loaded.cell, loaded.task.jobs[0]
    product = loaded.products[job.product]
    attempt = plan.jobs[0].chosen
    grasp = product.grasp(attempt.grasp)
    robot = Robot.from_cell(cell)
    T_base_object = T_base_world(cell) @ job.pick.matrix() @ T_rough_true
    held = held_object(product, grasp)
    obstacles = fixture_boxes(cell) + stock_boxes(cell, loaded.task.stock, loaded.products)
    worlds = {
        "free": World(robot, [*obstacles, resting_box(product, T_base_object)]),
        "holding": World(robot, obstacles, held),
    }
    opening = finger_opening(product, grasp.pose.matrix()) + APPROACH_MARGIN
    corrected = CorrectedJob(
        robot,
        worlds,
        grasp,
        min(opening, cell.gripper.max_width / 2),
        held.opening,
        loaded.task.planner.lift_height,
        pipeline_speeds(loaded.pipeline.stages),
        loaded.task.planner.pose_uncertainty.joint_margin,
        PlannerSettings.from_config(loaded.task.planner),
    )
    q_r1 = plan_request(attempt, "R1").segments[-1].q_end
    T_pregrasp = T_base_object @ grasp.pregrasp.pose.matrix()
    q = solve_ik(robot, robot.grasp_frame, T_pregrasp, robot.full_q(q_r1), robot.index.arm)
    return corrected, q[robot.index.arm]


def planned_ends(attempt) -> tuple[np.ndarray, np.ndarray]:
    return tuple(plan_request(attempt, r).segments[-1].q_end for r in ("R2", "R3"))


def test_at_the_rough_pose_the_plan_is_kept_as_it_is(crackers) -> None:
    loaded, plan = crackers
    job, q = corrected(loaded, plan, np.eye(4))
    result = continuation(job, plan.jobs[0].chosen, q)
    assert result.holds and result.changed == () and result.repose is None
    assert result.plan is plan.jobs[0].chosen


def test_the_corrected_pose_breaks_the_planned_lift_and_the_replan_finds_one_that_holds(
    turned,
) -> None:
    loaded, plan = turned
    attempt = plan.jobs[0].chosen
    job, q = corrected(loaded, plan, TURNED.matrix())
    assert moves(job, q, planned_ends(attempt)) is None  # the old plan's approach or lift is lost
    result = continuation(job, attempt, q)
    assert result.holds and result.margin >= job.required, result.summary()
    assert {"R2", "R3"} <= set(result.changed)
    start = result.repose.q_end if result.repose is not None else q
    if result.repose is not None:  # the repose keeps the camera where the servo put it
        T_now, T_then = job.robot.T_world_grasp(q), job.robot.T_world_grasp(start)
        assert np.allclose(T_now, T_then, atol=1e-3)
    # The stages' own moves, steered by the re-planned R2 and R3, stay inside the limits.
    approach, lift = moves(job, start, planned_ends(result.plan))
    for path in (approach.q, lift.q):
        assert np.all(path > job.robot.lower) and np.all(path < job.robot.upper)
    r4 = plan_request(result.plan, "R4")
    assert np.allclose(r4.segments[0].q[0], lift.q[-1], atol=1e-6) or reconnection_holds(
        job, lift.q[-1], r4
    )
    assert result.plan.requests[-1] is plan_request(attempt, "R5")  # R5 as planned


def test_a_reconnection_from_far_off_gets_a_planned_bridge_onto_r4(crackers) -> None:
    loaded, plan = crackers
    attempt = plan.jobs[0].chosen
    job, _ = corrected(loaded, plan, np.eye(4))
    r4 = plan_request(attempt, "R4")
    q_start = r4.segments[0].q[0].copy()
    q_start[6] -= 2.5  # the wrist turned far round: (4.9) would sweep the product through
    q_start[6] = max(q_start[6], job.robot.lower[6] + 0.05)
    bridged = onto_r4(job, q_start, r4)
    assert bridged is not None
    request, is_bridge = bridged
    if is_bridge:
        assert np.allclose(request.segments[0].q[0], q_start)
        assert np.allclose(request.segments[0].q_end, r4.segments[0].q[0], atol=1e-6)
        assert request.segments[1:] == r4.segments
    else:
        assert reconnection_holds(job, q_start, r4)


def test_the_pipeline_speeds_are_the_stages_own(shipped) -> None:
    speeds = pipeline_speeds(shipped.pipeline.stages)
    assert speeds.approach[0] == 0.05 and speeds.lift[0] == 0.05 and speeds.alpha == 3.0


def test_interpolated_moves_are_deterministic(crackers) -> None:
    """The re-plan's prediction is exact only because the stage's move is a function of its inputs."""
    loaded, plan = crackers
    job, q = corrected(loaded, plan, np.eye(4))
    T = job.robot.T_world_grasp(q)
    a = interpolated_move(job.robot, q, T @ _down(0.05), 0.05, 0.5)
    b = interpolated_move(job.robot, q, T @ _down(0.05), 0.05, 0.5)
    assert np.array_equal(a.q, b.q)


def _down(dz: float) -> np.ndarray:
    T = np.eye(4)
    T[2, 3] = dz
    return T


@pytest.mark.slow
def test_a_job_the_old_plan_cannot_lift_is_replanned_after_the_servo_end_to_end(
    turned, registry, tmp_path
) -> None:
    loaded, plan = turned
    outcome = execute(loaded, plan, tmp_path, registry).outcomes[0]
    assert outcome.success, outcome.line()
    (after,) = outcome.metrics["after_servo"]
    assert after["holds"] and {"R2", "R3"} <= set(after["changed"])
    assert outcome.details.get("drop_events", 0) == 0


@pytest.fixture(scope="module")
def two_grasps(crackers):
    """The crackers with a second front grasp 3 cm lower (the shipped products' top grasps do
    not reach the tray's far side, so no shipped job has a second feasible grasp), planned."""
    loaded, _ = crackers
    product = loaded.products["cracker_box"]
    front = product.grasp("front")
    lower = {"xyz": [0.0, 0.0, 0.12], "rpy": front.pose.rpy}
    pre = {"xyz": [0.12, 0.0, 0.12], "rpy": front.pose.rpy}
    low = front.model_copy(
        update={
            "name": "front_low",
            "pose": Pose(**lower),
            "pregrasp": front.pregrasp.model_copy(update={"pose": Pose(**pre)}),
        }
    )
    loaded = with_product(loaded, "cracker_box", grasps=[front, low])
    return loaded, plan_task(loaded.task, loaded.products, loaded.cell)


@pytest.mark.slow
def test_the_next_grasp_is_planned_from_the_servoed_arm_at_the_corrected_pose(two_grasps) -> None:
    """The 4.5 fallback after the servo, planner side: every other grasp, R1 from the arm."""
    loaded, plan = two_grasps
    job, q = corrected(loaded, plan, OFF.matrix())
    task, one = loaded.task, loaded.task.jobs[0]
    product = loaded.products[one.product]
    obstacles = fixture_boxes(loaded.cell) + stock_boxes(loaded.cell, task.stock, loaded.products)
    problems = grasp_problems(task, one, product, loaded.cell, obstacles, registered_pivot_aware())
    T_true = T_base_world(loaded.cell) @ one.pick.matrix() @ OFF.matrix()
    tried = plan.jobs[0].chosen_grasp
    attempts = list(replanned_grasps(problems, q, T_true, tried))
    assert [a.grasp for a in attempts] == [g.name for g in product.grasps if g.name != tried]
    feasible = [a for a in attempts if a.feasible]
    assert feasible, [a.message for a in attempts]
    r1 = plan_request(feasible[0], "R1").segments[0]
    assert np.allclose(r1.q[0], q)  # from where the servo left the arm, not from home
    grasp = product.grasp(feasible[0].grasp)
    T_pregrasp = job.robot.T_world_grasp(r1.q_end)
    assert np.allclose(T_pregrasp, T_true @ grasp.pregrasp.pose.matrix(), atol=1e-3)


@pytest.mark.slow
def test_after_the_fallback_the_job_goes_on_with_the_next_grasp_and_succeeds(
    two_grasps, registry
) -> None:
    """The executor's fallback on the simulator: from the chosen grasp's pre-grasp with the product
    at its corrected pose, the context switches to the next grasp, plays its R1, and the rest of
    the pipeline picks and places the product with it."""
    loaded, plan = two_grasps
    backend = simulated_cell(loaded)
    executor = JobExecutor(
        backend, Robot.from_cell(loaded.cell), loaded, registry, stage_product=ProductStager(loaded)
    )
    ctx = executor.context(plan.jobs[0], job_obstacles(loaded, plan)[0], ExecutionTrace())
    executor.stage_product(backend, ctx.job)
    backend.command_gripper_velocity(0.1)
    ctx.use_world("free", ctx.approach_opening)
    stages = loaded.pipeline.stages
    executor._run_stage(ctx, stages[0])  # R1 of the chosen grasp
    T_true = T_base_world(loaded.cell) @ ctx.job.pick.matrix() @ OFF.matrix()
    ctx.correct_object_pose(T_true)  # what the servo found
    before = ctx.grasp.name
    result = fallback(ctx, loaded.pipeline, registry)
    assert result is not None and ctx.grasp.name != before and "grasp" in result.changed
    assert result.holds, result.summary()
    ctx.plan = result.plan
    for stage in stages[2:]:
        if stage.skill != "push":
            executor._run_stage(ctx, stage)
    assert not any(e.kind == "drop" for e in backend.events())
