"""Visual servoing on the simulator (4.3.1): from a perturbed pre-grasp to the reference view.

The camera renders the textured product (runner/backends/sim/camera.py), the reference view is
the shipped capture; R1 is replaced by driving the arm to the pre-grasp computed from a wrong
object pose estimate, as after R1 with the rough pose of (4.5).
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from runner.api.observations import Intrinsics
from runner.backends.sim.capture import pregrasp_configuration, reach, tray_poses
from runner.backends.sim.sim_backend import SimBackend
from runner.execution.control_loop import ControlLoop
from runner.execution.execution_trace import ExecutionTrace
from runner.execution.joint_reference import CommandState
from runner.execution.stage_context import JobStageContext
from runner.robot import rot_z
from skills.servo.exceptions import ServoNotConvergedError, TooFewKeypointsError
from skills.servo.point_servo import PointServo, PointServoSettings
from skills.servo.reference_view import ReferenceView, T_grasp_camera
from skills.servo.servo_run import loop_period
from skills.visual_servo import VisualServo


def stage(cell, robot, product, grasp_name: str, offset, yaw: float, with_product: bool = True):
    """The context of the servo stage: product on the tray, arm at the pre-grasp of a wrong estimate."""
    grasp = product.grasp(grasp_name)
    rng = np.random.default_rng(0)
    T_true = next(
        T
        for T in tray_poses(cell, product)
        if pregrasp_configuration(robot, cell, grasp, T, rng) is not None
    )
    T_guess = T_true @ rot_z(yaw)
    T_guess[:3, 3] += offset
    backend = SimBackend.from_cell(cell, seed=1)
    reach(backend, pregrasp_configuration(robot, cell, grasp, T_guess, rng))
    if with_product:
        backend.add_product(product.name, product, T_true)
    return servo_context(backend, robot, cell, product, grasp), T_true


def servo_context(backend, robot, cell, product, grasp) -> JobStageContext:
    """The executor's stage context with what the servo reads (no plan, no collision world: R1 is
    replaced by `reach`); its control loop streams the servo's set-points."""
    trace = ExecutionTrace()
    loop = ControlLoop(backend, robot, 1.0 / cell.tactile.rate, trace)
    return JobStageContext(
        backend,
        robot,
        cell,
        None,
        None,
        product,
        grasp,
        None,
        loop,
        trace,
        None,
        {},
        np.eye(4),
        0.0,
    )


@pytest.mark.slow
def test_servo_converges_from_a_perturbed_pregrasp_under_1_mm(cell, robot, product):
    """3 cm and 5 deg off: under 1 mm feature error in at most three runs; object pose corrected."""
    P_B = product("P_B")
    ctx, T_true = stage(cell, robot, P_B, "front", offset=[0.03, -0.02, 0.0], yaw=np.radians(5))
    result = VisualServo().servo(ctx)
    assert result.converged and result.runs <= 3
    assert result.final_error < 1e-3
    assert result.error_history[0] > 0.02  # it started well off
    assert np.linalg.norm(result.T_world_object[:3, 3] - T_true[:3, 3]) < 2e-3
    assert np.linalg.norm(pin.log3(result.T_world_object[:3, :3].T @ T_true[:3, :3])) < np.radians(
        0.5
    )
    T_reached = robot.T_world_grasp(ctx.backend.joint_state().position)
    T_wanted = T_true @ ctx.grasp.pregrasp.pose.matrix()
    assert np.linalg.norm(T_reached[:3, 3] - T_wanted[:3, 3]) < 2e-3


# Corners of the campaign's pick spread (--pose-error 0.01 5): x, y [m], yaw [deg]
SPREAD_CORNERS = [(0.01, 0.01, 5.0), (-0.01, -0.01, -5.0), (0.01, -0.01, -5.0), (-0.01, 0.01, 5.0)]


@pytest.mark.slow
@pytest.mark.parametrize("name, grasp", [("tea_box", "front"), ("P_B", "top")])
@pytest.mark.parametrize("dx, dy, yaw", SPREAD_CORNERS)
def test_servo_converges_in_one_run_from_every_corner_of_the_pick_spread(
    cell, robot, product, name, grasp, dx, dy, yaw
):
    """A rough pose 1 cm and 5 deg off keeps the product in the pre-grasp view: one run, under
    1 mm, the pose within 2 mm (the campaign's too_few_keypoints came from a product hanging in
    the hand in front of the view, not from the spread)."""
    ctx, T_true = stage(cell, robot, product(name), grasp, [dx, dy, 0.0], np.radians(yaw))
    result = VisualServo().servo(ctx)
    assert result.converged and result.runs == 1 and result.final_error < 1e-3
    assert result.keypoints >= 5 * VisualServo.Params().min_keypoints
    assert np.linalg.norm(result.T_world_object[:2, 3] - T_true[:2, 3]) < 2e-3


def test_servo_without_the_product_in_view_fails_with_too_few_keypoints(cell, robot, product):
    """Nothing to match (the tray is plain grey): TooFewKeypointsError, after every run, not a crash."""
    P_A = product("P_A")
    ctx, _ = stage(cell, robot, P_A, "front", offset=[0.0, 0.0, 0.0], yaw=0.0, with_product=False)
    params = VisualServo.Params(runs=3)
    with pytest.raises(TooFewKeypointsError) as failure:
        VisualServo(params).servo(ctx)
    assert failure.value.runs == 3
    assert failure.value.found < params.min_keypoints


@pytest.mark.slow
def test_a_run_cut_short_is_continued_by_the_next_run(cell, robot, product):
    """Runs in a row (4.3.1): with 2 s per run the first ends above tolerance, a later one converges."""
    ctx, _ = stage(
        cell, robot, product("P_A"), "front", offset=[0.02, -0.02, 0.0], yaw=np.radians(3)
    )
    result = VisualServo(VisualServo.Params(timeout=2.0)).servo(ctx)
    assert result.converged and 2 <= result.runs <= 3
    assert result.final_error < 1e-3


def test_a_servo_out_of_runs_above_tolerance_is_named_not_converged(cell, robot, product):
    """One short run from 3 cm off cannot reach 1 mm: ServoNotConvergedError with the error it ended at."""
    ctx, _ = stage(cell, robot, product("P_A"), "front", offset=[0.03, 0.0, 0.0], yaw=0.0)
    params = VisualServo.Params(runs=1, timeout=0.3)
    with pytest.raises(ServoNotConvergedError) as failure:
        VisualServo(params).servo(ctx)
    assert failure.value.kind == "servo_not_converged" and failure.value.runs == 1
    assert failure.value.error > params.tolerance


def test_servo_starts_once_the_arm_has_reached_the_rough_pregrasp(cell, robot, product):
    """4.3.1: the servo is activated when the robot has reached the pre-grasp; started on an arm
    still moving there, it waits instead of re-targeting it mid-motion, and needs no correction."""
    P_A = product("P_A")
    ctx, T_true = stage(cell, robot, P_A, "front", offset=[0.0, 0.0, 0.0], yaw=0.0)
    q_pregrasp = ctx.backend.joint_state().position.copy()
    reach(ctx.backend, q_pregrasp + np.array([0.0, 0.05, 0.0, -0.05, 0.0, 0.05, 0.0]))
    ctx.loop.command = CommandState.at_rest(
        q_pregrasp
    )  # R1's last set-point, the arm still on its way
    result = VisualServo().run(ctx)
    assert result.metrics["converged"] and result.metrics["frames"] == 1
    T_base_true = np.linalg.solve(cell.robot.base.matrix(), T_true)
    assert np.linalg.norm(result.T_base_object[:3, 3] - T_base_true[:3, 3]) < 1e-3
    # Every set-point went through the control loop (its checks): the trace reaches the clock.
    assert len(ctx.trace.t) > 10 and ctx.trace.t[-1] == pytest.approx(ctx.backend.time())


def test_the_servo_loop_runs_on_whole_camera_frames_never_faster_than_the_camera():
    """10 Hz on a 30 Hz camera: every third frame; a rate above the camera's: every frame."""
    assert loop_period(30.0, 10.0) == pytest.approx(0.1)
    assert loop_period(30.0, 12.0) == pytest.approx(2 / 30)  # the nearest whole number of frames
    assert loop_period(30.0, 60.0) == pytest.approx(1 / 30)


def test_frames_are_searched_around_the_product_until_one_is_lost(cell, robot, product):
    """The tracker of 4.3.1: after a match the next frame is searched in a window around the matched
    keypoints (and still matches there); a frame without the product sends it back to the whole image."""
    P_A = product("P_A")
    seen, _ = stage(cell, robot, P_A, "front", offset=[0.01, 0.0, 0.0], yaw=0.0)
    empty, _ = stage(
        cell, robot, P_A, "front", offset=[0.01, 0.0, 0.0], yaw=0.0, with_product=False
    )
    cam = cell.camera
    intrinsics = Intrinsics(cam.fx, cam.fy, cam.cx, cam.cy, cam.width, cam.height)
    T_g_c = T_grasp_camera(robot, cell.robot.grasp_frame, cell.robot.camera_frame)
    servo = PointServo(
        ReferenceView.load(P_A.grasp("front").pregrasp, intrinsics, T_g_c), PointServoSettings()
    )
    first = servo.step(seen.backend.rgbd())
    window = servo.window
    assert first.T_current_reference is not None and window is not None
    assert (window.right - window.left) * (
        window.bottom - window.top
    ) < 0.8 * cam.width * cam.height
    assert (
        servo.step(seen.backend.rgbd()).keypoints >= 0.8 * first.keypoints
    )  # as many within the window
    assert servo.step(empty.backend.rgbd()).T_current_reference is None and servo.window is None
