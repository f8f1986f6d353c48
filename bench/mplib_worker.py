"""mplib side of bench_planning_peers.py: runs in mplib's own venv, never imports the project.

    <mplib venv>/bin/python bench/mplib_worker.py QUERIES.json SRDF

Reads query indices on stdin (one per line), answers one JSON line each on stdout: whether
mplib's OMPL planner (RRTConnect, simplified) found a path, the wall and CPU time of that one
`OMPLPlanner.plan` call [s] and the path [n, 7] (joint order of the query). The scene of a
query (boxes inflated by the clearance, the held product attached to the grasp frame, finger
openings) is built before the clock starts.
"""

from __future__ import annotations

import json
import sys
import time

import numpy as np
from mplib import Planner, Pose
from mplib.collision_detection.fcl import Box, CollisionObject, FCLObject


def pose(T: list) -> Pose:
    """An mplib Pose from a 4x4 homogeneous matrix (row-major lists)."""
    return Pose(np.asarray(T, float))


class Worker:
    """One mplib Planner for the robot; each query's boxes and attached product set per call."""

    def __init__(self, queries: dict, srdf: str) -> None:
        self.robot = queries["robot"]
        self.queries = queries["queries"]
        self.planner = Planner(
            self.robot["urdf"], self.robot["move_group"], srdf=srdf, verbose=False
        )
        self.joints = self.planner.user_joint_names
        self.arm = [self.joints.index(n) for n in self.robot["arm_joints"]]
        self.boxes: list[str] = []

    def full_q(self, by_name: dict[str, float]) -> np.ndarray:
        """mplib's qpos vector from joint values by name."""
        return np.array([by_name[n] for n in self.joints], float)

    def stage(self, q: dict) -> None:
        """The query's boxes and held product in mplib's world, the fingers at their opening."""
        world = self.planner.planning_world
        for name in self.boxes:
            world.remove_object(name)
        self.boxes = []
        for k, box in enumerate(q["mplib"]["boxes"]):
            name = f"box{k}"
            shape = CollisionObject(Box(*box["size"]))
            world.add_object(FCLObject(name, pose(box["T"]), [shape], [Pose()]))
            self.boxes.append(name)
            for link in self.robot["static_links"]:  # shelfbot: static against static
                world.get_allowed_collision_matrix().set_entry(name, link, True)
        world.detach_object("held", True)
        held = q["mplib"]["held"]
        if held is not None:
            link = self.planner.link_name_2_idx[self.robot["grasp_link"]]
            world.attach_object(
                "held",
                Box(*held["size"]),
                self.planner.robot.get_name(),
                link,
                pose(held["T_link_box"]),
                self.robot["touch_links"],
            )
        start = self.full_q(q["mplib"]["start"])
        self.planner.robot.set_qpos(start, True)

    def plan(self, index: int) -> dict:
        """One timed planning call for query `index`."""
        q = self.queries[index]
        self.stage(q)
        start = self.full_q(q["mplib"]["start"])[self.arm]
        goals = [np.asarray(g, float) for g in q["goals_arm"]]
        wall, cpu = time.perf_counter(), time.process_time()
        status, path = self.planner.planner.plan(
            start, goals, time=q["time_limit"], range=0.0, simplify=True
        )
        cpu, wall = time.process_time() - cpu, time.perf_counter() - wall
        ok = status == "Exact solution"
        return {"ok": ok, "wall": wall, "cpu": cpu, "path": np.asarray(path).tolist() if ok else []}


def main() -> None:
    with open(sys.argv[1]) as f:
        worker = Worker(json.load(f), sys.argv[2])
    print(json.dumps({"ready": True, "joints": list(worker.joints)}), flush=True)
    for line in sys.stdin:
        print(json.dumps(worker.plan(int(line))), flush=True)


if __name__ == "__main__":
    main()
