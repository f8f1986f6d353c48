"""Joint-space planning queries recorded from dry runs of a task, for bench_planning_peers.py.

A query is one `ManipulatorPlanner.plan_path` call on the arm joints without path constraints
(the requests R1..R5 and Algorithm 1's standard re-plans): the world (boxes, held product,
clearance), the augmented start and goal configurations and the planner settings. Each query
also carries the same scene in a peer's terms (mplib): boxes inflated by the clearance, the
held product as a box attached to the grasp frame, start joints by name.
"""

from __future__ import annotations

import time
from dataclasses import asdict
from pathlib import Path

import numpy as np
import pinocchio as pin

from runner.config.fixture import Box
from runner.config.loader import ConfigLoader
from runner.planning import chain_requests, task_planner
from runner.planning.cell_scene import fixture_boxes, stock_boxes
from runner.planning.manipulator_planner import ManipulatorPlanner
from runner.planning.motion_planner import PlannerSettings
from runner.registry import SkillRegistry
from runner.robot import Robot, rot_z
from runner.world import HELD_OBJECT_CLEARANCE, Clearance, HeldObject, World


def link_of(robot: Robot, geom: pin.GeometryModel, k: int) -> str:
    """The URDF link a geometry object of the robot belongs to."""
    return robot.augmented.frames[geom.geometryObjects[k].parentFrame].name


def skipped_link_pairs(world: World) -> list[tuple[str, str]]:
    """Robot link pairs shelfbot never checks (same or adjacent joints): the peer's SRDF."""
    geom, robot = world.geom, world.robot
    robot_ids = range(len(robot.collision_model.geometryObjects))
    checked = {(p.first, p.second) for p in geom.collisionPairs}
    pairs = set()
    for a in robot_ids:
        for b in robot_ids:
            if a < b and (a, b) not in checked:
                pairs.add(tuple(sorted((link_of(robot, geom, a), link_of(robot, geom, b)))))
    return sorted(pairs)


def held_attachment(world: World, q0: np.ndarray) -> dict | None:
    """The held box for the peer: size [m] and pose in the grasp-frame link (4x4).

    shelfbot shrinks the held box by HELD_OBJECT_CLEARANCE and checks it against the boxes with
    its own margin; the peer inflates the boxes by the robot's clearance, so the attached box
    grows by the difference to keep the same distance to the boxes.
    """
    held: HeldObject | None = world.held
    if held is None:
        return None
    margin = world.clearance.held_object
    margin = margin + HELD_OBJECT_CLEARANCE if margin > 0 else 0.0
    grow = margin - world.clearance.robot
    size = np.maximum(np.asarray(held.size) - 2 * HELD_OBJECT_CLEARANCE, 1e-3) + 2 * grow
    T_centre = np.eye(4)
    T_centre[2, 3] = held.size[2] / 2
    theta = float(q0[world.robot.index.pivot])
    T = rot_z(theta) @ held.T_grasp_object0 @ T_centre
    return {"size": size.tolist(), "T_link_box": T.tolist()}


def peer_scene(world: World, q0: np.ndarray) -> dict:
    """The query's world in a peer's terms: inflated boxes, attached product, joints by name."""
    c = world.clearance.robot
    boxes = [
        {"size": (np.asarray(b.size) + 2 * c).tolist(), "T": np.asarray(b.T_world_box).tolist()}
        for b in world.boxes
    ]
    model = world.robot.augmented
    start = {
        name: float(q0[model.joints[model.getJointId(name)].idx_q])
        for name in (*world.robot.spec.arm_joints, *world.robot.spec.finger_joints)
    }
    return {"boxes": boxes, "held": held_attachment(world, q0), "start": start}


def query_record(
    planner: ManipulatorPlanner, q0: np.ndarray, goals: list, label: str, seed: int
) -> dict:
    """One recorded query: enough to rebuild shelfbot's planner and the peer's scene."""
    world, arm = planner.world, planner.robot.index.arm
    held = None
    if world.held is not None:
        held = {k: np.asarray(v).tolist() for k, v in asdict(world.held).items() if k != "name"}
        held["name"] = world.held.name
    return {
        "class": label,
        "task_seed": seed,
        "boxes": [
            {"name": b.name, "size": list(b.size), "T": np.asarray(b.T_world_box).tolist()}
            for b in world.boxes
        ],
        "held": held,
        "clearance": asdict(world.clearance),
        "q0": np.asarray(q0).tolist(),
        "goals": [np.asarray(g).tolist() for g in goals],
        "goals_arm": [np.asarray(g)[arm].tolist() for g in goals],
        "settings": asdict(planner.settings),
        "time_limit": planner.settings.time_limit,
        "mplib": peer_scene(world, q0),
    }


def rebuild(robot: Robot, query: dict) -> tuple[ManipulatorPlanner, np.ndarray, list]:
    """shelfbot's planner, start and goals of a recorded query."""
    boxes = [
        Box(b["name"], np.asarray(b["T"]), tuple(b["size"]), b["name"]) for b in query["boxes"]
    ]
    held = None
    if query["held"] is not None:
        h = query["held"]
        held = HeldObject(
            h["name"],
            np.asarray(h["size"]),
            np.asarray(h["T_grasp_object0"]),
            np.asarray(h["com"]),
            float(h["opening"]),
        )
    world = World(robot, boxes, held, Clearance(**query["clearance"]))
    planner = ManipulatorPlanner(robot, world, PlannerSettings(**query["settings"]))
    return planner, np.asarray(query["q0"]), [np.asarray(g) for g in query["goals"]]


class Recorder:
    """Wraps the planner's `plan_path` and the chain's `request` while a dry run plans."""

    def __init__(self) -> None:
        self.queries: list[dict] = []
        self.label = "?"
        self.seed = 0

    def install(self) -> tuple:
        """Patch the two methods (for this process only); returns the originals for `remove`."""
        plan_path, request = ManipulatorPlanner.plan_path, chain_requests.ChainRequests.request
        recorder = self

        def recorded_plan_path(self, q0, goals, active, constraints=(), refine=1, iterations=None):
            plain = (
                list(active) == list(self.robot.index.arm)
                and not constraints
                and refine == 1
                and iterations is None
            )
            if plain:
                recorder.queries.append(
                    query_record(self, q0, goals, recorder.label, recorder.seed)
                )
            return plan_path(self, q0, goals, active, constraints, refine, iterations)

        def labelled_request(self, r, *args):
            recorder.label = r.name
            return request(self, r, *args)

        ManipulatorPlanner.plan_path = recorded_plan_path
        chain_requests.ChainRequests.request = labelled_request
        return plan_path, request

    @staticmethod
    def remove(originals: tuple) -> None:
        """Put the original methods back: the timed runs must not record (or pay for it)."""
        ManipulatorPlanner.plan_path, chain_requests.ChainRequests.request = originals


def record(task_path: Path, seeds: list[int]) -> tuple[list[dict], Robot, float]:
    """Every plain query of dry runs of the task's jobs over `seeds`, the robot, the time [s]."""
    loaded = ConfigLoader(SkillRegistry.default()).load_task(task_path)
    task, cell, library = loaded.task, loaded.cell, loaded.products
    recorder = Recorder()
    originals = recorder.install()
    started = time.perf_counter()
    try:
        for seed in seeds:
            recorder.seed = seed
            planner = task.planner.model_copy(update={"seed": seed})
            seeded = task.model_copy(update={"planner": planner})
            obstacles = fixture_boxes(cell) + stock_boxes(cell, task.stock, library)
            for job in task.jobs:
                task_planner.plan_job(seeded, job, library[job.product], cell, list(obstacles))
    finally:
        Recorder.remove(originals)
    return recorder.queries, Robot.from_cell(cell), time.perf_counter() - started


def robot_description(robot: Robot, world: World) -> dict:
    """What the peer needs of the robot: URDF, move group, joints, touch links, SRDF pairs."""
    finger_joints = {robot.augmented.getJointId(n) for n in robot.spec.finger_joints}
    touch = sorted(
        {
            link_of(robot, world.geom, k)
            for k, o in enumerate(world.geom.geometryObjects)
            if o.parentJoint in finger_joints
        }
    )
    static = sorted(
        {
            link_of(robot, world.geom, k)
            for k, o in enumerate(robot.collision_model.geometryObjects)
            if o.parentJoint == 0
        }
    )
    return {
        "static_links": static,
        "urdf": str(robot.urdf),
        "move_group": robot.grasp_frame,
        "grasp_link": robot.grasp_frame,
        "arm_joints": list(robot.spec.arm_joints),
        "touch_links": touch,
        "disabled_pairs": skipped_link_pairs(world),
    }
