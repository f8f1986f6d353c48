"""Perception numbers: servo convergence per product/grasp from a perturbed pre-grasp, capture time,
rub calibration errors vs the sim truth, and the cost of one servo frame by part (render, ORB,
matching, lifting, rigid fit; on P_A and tea_box 1 cm / 2 deg off), and the cost of one placement
inspection (P_B standing at its facing, seen from 0.35 m in front). Medians over --runs
repetitions for wall times (--runs 30 or more for `frame` and `inspect`).

    .venv/bin/python bench/bench_perception.py [--runs 3] [--only servo|capture|rub|frame|inspect]
"""

import argparse
import shutil
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np
import pinocchio as pin

from runner.api.observations import Intrinsics
from runner.backends.sim.capture import capture_product, pregrasp_configuration, reach, tray_poses
from runner.backends.sim.sim_backend import SimBackend
from runner.config.loader import ConfigLoader
from runner.config.task import PlaceTarget
from runner.execution.control_loop import ControlLoop
from runner.execution.execution_trace import ExecutionTrace
from runner.execution.placement_inspection import inspect
from runner.execution.placement_observation import target_area
from runner.execution.stage_context import JobStageContext
from runner.registry import SkillRegistry
from runner.robot import Robot, rot_z
from skills.rub_calibration import calibrate_on
from skills.servo.point_lifting import lift
from skills.servo.point_servo import PointServo, PointServoSettings
from skills.servo.reference_view import ReferenceView, T_grasp_camera
from skills.servo.rigid_fit import ransac_rigid
from skills.visual_servo import VisualServo

ROOT = Path(__file__).resolve().parents[1]
NAMES = ["P_A", "P_B", "cracker_box", "pasta_box", "tea_box"]


def servo_case(cell, robot, product, grasp_name, offset, yaw):
    grasp = product.grasp(grasp_name)
    rng = np.random.default_rng(0)
    T_true = next(
        T
        for T in tray_poses(cell, product)
        if pregrasp_configuration(robot, cell, grasp, T, rng) is not None
    )
    T_guess = T_true @ rot_z(yaw)
    T_guess[:3, 3] += offset
    q = pregrasp_configuration(robot, cell, grasp, T_guess, rng)
    if q is None:
        return None
    be = SimBackend.from_cell(cell, seed=1)
    reach(be, q)
    be.add_product(product.name, product, T_true)
    trace = (
        ExecutionTrace()
    )  # the servo streams through a stage context's control loop, as in a run
    loop = ControlLoop(be, robot, 1.0 / cell.tactile.rate, trace)
    ctx = JobStageContext(
        be, robot, cell, None, None, product, grasp, None, loop, trace, None, {}, np.eye(4), 0.0
    )
    t = time.perf_counter()
    try:
        res = VisualServo().servo(ctx)
    except Exception as exc:
        return dict(fail=type(exc).__name__, wall=time.perf_counter() - t)
    wall = time.perf_counter() - t
    dp = np.linalg.norm(res.T_world_object[:3, 3] - T_true[:3, 3])
    dr = np.degrees(np.linalg.norm(pin.log3(res.T_world_object[:3, :3].T @ T_true[:3, :3])))
    return dict(
        runs=res.runs,
        err_mm=res.final_error * 1e3,
        start_mm=res.error_history[0] * 1e3,
        sim_s=res.duration,
        wall_s=wall,
        pose_mm=dp * 1e3,
        pose_deg=dr,
    )


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--only", default="servo,capture,rub")
    a = ap.parse_args()
    loader = ConfigLoader(SkillRegistry.default())
    cell = loader.load(ROOT / "cells/action_cube.yaml", "cell")
    robot = Robot.from_cell(cell)
    products = {n: loader.load(ROOT / f"objects/{n}.yaml", "object") for n in NAMES}
    if "servo" in a.only:
        servo_all(cell, robot, products)
    if "capture" in a.only:
        capture_all(cell, a)
    if "rub" in a.only:
        rub_all(cell, products, a)
    if "frame" in a.only:
        frame_costs(cell, robot, products, a)
    if "inspect" in a.only:
        inspection_cost(cell, products["P_B"], a)


def servo_all(cell, robot, products):
    print(
        "== servo (offset +-[3, -2, 0] cm, yaw +-5 deg: the first whose pre-grasp the arm reaches)"
    )
    for n, p in products.items():
        for g in p.grasps:
            for sign in (1, -1):
                r = servo_case(
                    cell, robot, p, g.name, [0.03 * sign, -0.02 * sign, 0.0], np.radians(5) * sign
                )
                if r is not None:
                    print(
                        n,
                        g.name,
                        f"sign {sign:+d}",
                        {
                            k: (round(float(v), 3) if not isinstance(v, str) else v)
                            for k, v in r.items()
                        },
                    )
                    break


def frame_costs(cell, robot, products, a):
    print("== one servo frame [ms] by part, of", a.runs, "(the servo's matcher settings)")
    for n in ("P_A", "tea_box"):
        product, grasp = products[n], products[n].grasp("front")
        rng = np.random.default_rng(0)
        T_true = next(
            T
            for T in tray_poses(cell, product)
            if pregrasp_configuration(robot, cell, grasp, T, rng) is not None
        )
        T_guess = T_true @ rot_z(0.03)
        T_guess[:3, 3] += [0.008, -0.006, 0.0]
        be = SimBackend.from_cell(cell, seed=1)
        reach(be, pregrasp_configuration(robot, cell, grasp, T_guess, rng))
        be.add_product(n, product, T_true)
        cam = cell.camera
        intrinsics = Intrinsics(cam.fx, cam.fy, cam.cx, cam.cy, cam.width, cam.height)
        ref = ReferenceView.load(
            grasp.pregrasp,
            intrinsics,
            T_grasp_camera(robot, cell.robot.grasp_frame, cell.robot.camera_frame),
        )
        servo = PointServo(ref, PointServoSettings())
        frame = be.sim.arm.params.spec.camera_frame
        T_wc = be.sim.arm.T_world_frame(frame)
        image = be.camera.render(T_wc, be.scene, 0.0, frame)
        servo.step(image)  # sets the window, as in a run
        feats = servo.matcher.detect(image.rgb, servo.window)
        matches = servo.matcher.match(feats, servo.reference_features)
        cur = lift(matches.current, image.depth, image.intrinsics)
        s, s_star = (
            cur.points[cur.valid],
            servo.reference_points.points[matches.reference_index][cur.valid],
        )
        parts = {
            "render": lambda: be.camera.render(T_wc, be.scene, 0.0, frame),
            "orb": lambda: servo.matcher.detect(image.rgb, servo.window),
            "match": lambda: servo.matcher.match(feats, servo.reference_features),
            "lift": lambda: lift(matches.current, image.depth, image.intrinsics),
            "fit": lambda: ransac_rigid(s_star, s, 0.004, np.random.default_rng(0)),
            "step": lambda: servo.step(image),
        }
        times = {k: [timed(f) for _ in range(a.runs)] for k, f in parts.items()}
        print(
            n,
            f"{len(feats.pixels)} keypoints in {tuple(servo.window)}, {len(matches.current)} matches; "
            "median (min, the unloaded cost on a shared machine):",
            {k: f"{1e3 * statistics.median(t):.2f} ({1e3 * min(t):.2f})" for k, t in times.items()},
        )


def inspection_cost(cell, product, a):
    """One inspection of P_B standing upright at the centre of the left shelf's top layer."""
    area = target_area(
        cell, PlaceTarget(fixture="left_shelf", layer="top", facing="center"), product
    )
    be = SimBackend.from_cell(cell, seed=11)
    be.add_product("pb", product, area.T_world_target)
    T_target = area.T_world_target
    centre = T_target[:3, 3] + T_target[:3, 2] * area.size[2] / 2
    eye = centre + 0.35 * T_target[:3, 0]
    z = (centre - eye) / np.linalg.norm(centre - eye)
    x = np.cross(z, [0.0, 0.0, -1.0]) / np.linalg.norm(np.cross(z, [0.0, 0.0, -1.0]))
    T_camera = np.eye(4)
    T_camera[:3, :3], T_camera[:3, 3] = np.column_stack([x, np.cross(z, x), z]), eye
    image = be.camera.render(T_camera, be.scene, 0.0, "camera_optical_frame")
    boxes = [b for f in cell.fixtures for b in f.collision_boxes()]
    seen = inspect(image, T_camera, area, boxes, (0.0, 0.0))
    times = [
        timed(lambda: inspect(image, T_camera, area, boxes, (0.0, 0.0))) for _ in range(a.runs)
    ]
    print(
        f"== placement inspection of P_B: {seen.state}, {seen.points} face points, offset"
        f" {seen.distance * 1e3:.2f} mm; median {1e3 * statistics.median(times):.2f} ms"
        f" (min {1e3 * min(times):.2f}) of {a.runs}"
    )


def timed(f):
    t = time.perf_counter()
    f()
    return time.perf_counter() - t


def capture_all(cell, a):
    print("== capture wall time per product (2 views), median of", a.runs)
    for n in NAMES:
        times = []
        for _ in range(a.runs):
            d = Path(tempfile.mkdtemp())
            shutil.copytree(ROOT / "objects", d / "objects")
            t = time.perf_counter()
            capture_product(cell, d / f"objects/{n}.yaml")
            times.append(time.perf_counter() - t)
            shutil.rmtree(d)
        print(n, f"{statistics.median(times):.2f} s")


def rub_all(cell, products, a):
    print("== rub calibration")
    for n, p in products.items():
        times = []
        for _ in range(a.runs):
            t = time.perf_counter()
            cal = calibrate_on(SimBackend.from_cell(cell, seed=0), cell, p)
            times.append(time.perf_counter() - t)
        f = cal.fit
        print(
            n,
            f"mu {f.mu:.4f} (truth {p.sim.mu}, {100 * (f.mu / p.sim.mu - 1):+.1f} %)",
            f"beta_A {f.beta_A:.4g} (truth {p.sim.beta_A:.4g}, {100 * (f.beta_A / p.sim.beta_A - 1):+.1f} %)",
            f"wall {statistics.median(times):.2f} s, sim {cal.record.time[-1]:.2f} s",
        )


main()
