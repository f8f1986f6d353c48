"""What every stage of a job sees: the backend, the plan, the commanded state, the grasp controller, the trace.

Attribute names are the interface skills (also third-party ones) rely on:
backend (runner.api.backend.Backend), robot (runner.robot.Robot), cell, product (ObjectConfig),
grasp (config Grasp), job (config Job), task (TaskConfig), plan (the chosen GraspAttempt),
loop (ControlLoop: command, controller, step/follow/hold), trace (ExecutionTrace), params
(the stage's validated Params), stage (its name), T_base_object (the object pose estimate,
corrected by visual servoing), worlds (collision worlds "free" and "holding"), metrics, inspections
(the placement inspections of the job, runner.execution.placement_record.Inspection).
Poses named T_base_* are in the robot base frame, the planner's frame.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, NamedTuple

import numpy as np

from runner.api.backend import Backend
from runner.config.cell import CellConfig
from runner.config.object import Grasp, ObjectConfig
from runner.config.task import Job, TaskConfig
from runner.execution.control_loop import ControlLoop
from runner.execution.exceptions import UnknownRequestError
from runner.execution.execution_trace import ExecutionTrace
from runner.execution.grasp_controller import GraspController
from runner.execution.placement_record import Inspection
from runner.planning.cell_scene import resting_box
from runner.planning.task_plan import GraspAttempt, RequestResult
from runner.robot import Robot
from runner.world import HeldObject, World


class StageResult(NamedTuple):
    """What a stage reports: a message, its metrics, and (servoing) a corrected object pose T_base_object."""

    message: str = ""
    metrics: dict | None = None
    T_base_object: np.ndarray | None = None


@dataclass
class StageContext:
    """Shared, explicit state of one job's execution (see the module docstring for the field names)."""

    backend: Backend
    robot: Robot
    cell: CellConfig
    task: TaskConfig
    job: Job
    product: ObjectConfig
    grasp: Grasp
    plan: GraspAttempt
    loop: ControlLoop
    trace: ExecutionTrace
    held: HeldObject
    worlds: dict[str, World]
    T_base_object: np.ndarray
    approach_opening: float
    obstacles: list = field(default_factory=list)  # the planner's boxes of this job (no product to pick)
    params: Any = None
    stage: str = ""
    metrics: dict = field(default_factory=dict)
    inspections: list[Inspection] = field(default_factory=list)

    @property
    def controller(self) -> GraspController | None:
        """The installed grasp controller (None until the fingers closed)."""
        return self.loop.controller

    def request(self, name: str) -> RequestResult:
        """The planned request R_i of the chosen plan."""
        for request in self.plan.requests:
            if request.name == name:
                return request
        raise UnknownRequestError(name, [r.name for r in self.plan.requests])

    def T_base_grasp(self) -> np.ndarray:
        """Grasp frame at the commanded configuration (4,4), base frame."""
        return self.robot.T_world_grasp(self.loop.command.q)

    def use_world(self, name: str, opening: float) -> None:
        """Check the command against collision world `name` with fingers `opening` [m] apart from centre."""
        self.loop.world = self.worlds[name]
        self.loop.opening = opening

    def correct_object_pose(self, T_base_object: np.ndarray) -> None:
        """A better estimate of the product's pose (visual servoing): the free world's box moves with it."""
        self.T_base_object = np.asarray(T_base_object, float)
        checking_free = self.loop.world is self.worlds.get("free")
        resting = resting_box(self.product, self.T_base_object)
        self.worlds["free"] = World(self.robot, [*self.obstacles, resting])
        if checking_free:
            self.loop.world = self.worlds["free"]

    def add_metric(self, key: str, value: Any) -> None:
        """A metric of the job; list-valued keys accumulate."""
        self.metrics.setdefault(key, []).append(value)
