"""The executor's implementation of the stage contract (runner.api.stage.StageContext) for one job.

It owns what a stage must not hold: the backend, the control loop, the execution trace and the
collision worlds. A stage reaches them only through the protocol's methods, so every arm
set-point goes through the loop's collision, fault and drop checks. Poses named T_base_* are in
the robot base frame, the planner's frame.
Its `inspections` are the job's placement inspections (runner.execution.placement_record).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from pydantic import BaseModel

from runner.api.backend import Backend
from runner.api.observations import BackendEvent, FingerWrench, GripperState, JointState, RGBDImage
from runner.config.cell import CellConfig
from runner.config.object import Grasp, ObjectConfig
from runner.config.task import Job, TaskConfig
from runner.execution.control_loop import ControlLoop
from runner.execution.exceptions import UnknownRequestError
from runner.execution.execution_trace import ExecutionTrace
from runner.execution.grasp_controller import GraspController
from runner.execution.joint_reference import (
    CommandState,
    PlannedPath,
    Reference,
    SampledSpline,
)
from runner.execution.placement_record import Inspection
from runner.execution.request_playback import play
from runner.execution.sensor_recording import half_resolution
from runner.execution.timed_cartesian_move import JointMove, interpolated_move
from runner.planning.cell_scene import resting_box
from runner.planning.task_plan import GraspAttempt, RequestResult
from runner.robot import Robot
from runner.world import HeldObject, World

# The planner re-checks its paths every 10 ms; between those samples a held object may graze an
# obstacle by a millimetre or two. The execution check shrinks the held box by this much more per
# side, so it reports real collisions, not the plan's own grazing [m].
GRAZE_TOLERANCE = 0.002


def checked(held: HeldObject) -> HeldObject:
    """The held object as the execution collision check sees it (GRAZE_TOLERANCE smaller)."""
    return dataclasses.replace(held, size=np.maximum(held.size - 2 * GRAZE_TOLERANCE, 1e-3))


KEYPOINT_PERIOD = 0.5  # [s] between the servo frames a recording keeps with their matches


@dataclass
class JobStageContext:
    """One job's execution state; stages see it as runner.api.stage.StageContext."""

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
    obstacles: list = field(
        default_factory=list
    )  # the planner's boxes of this job (no product to pick)
    params: BaseModel | None = None
    stage: str = ""
    metrics: dict = field(default_factory=dict)
    inspections: list[Inspection] = field(default_factory=list)
    last_frame: tuple[float, RGBDImage] | None = None  # what rgbd() served last, and when [s]

    # -- facts ------------------------------------------------------------------------------------
    def request(self, name: str) -> RequestResult:
        """The planned request R_i of the chosen plan."""
        for request in self.plan.requests:
            if request.name == name:
                return request
        raise UnknownRequestError(name, [r.name for r in self.plan.requests])

    def T_base_grasp(self) -> np.ndarray:
        """Grasp frame at the commanded configuration (4,4), base frame."""
        return self.robot.T_world_grasp(self.loop.command.q)

    # -- motions ----------------------------------------------------------------------------------
    @property
    def command(self) -> CommandState:
        """The commanded arm state."""
        return self.loop.command

    @property
    def period(self) -> float:
        """The loop's current sample period [s]."""
        return self.loop.period

    def step(self, setpoint: Reference | CommandState) -> None:
        """One checked sample of the loop."""
        self.loop.step(setpoint)

    def follow(
        self, reference: Callable[[float], Reference | CommandState], duration: float
    ) -> None:
        """Stream reference(τ) through the loop for `duration` [s]."""
        self.loop.follow(reference, duration)

    def play(
        self, path: PlannedPath, reference: Callable[[float], Reference], duration: float
    ) -> None:
        """Play a planned path segment by segment with its pivot checks (request_playback.play)."""
        play(self, path, reference, duration)

    def move(self, move: JointMove) -> None:
        """Stream a timed joint move through the loop."""
        sampled = SampledSpline(move.spline, self.loop.taus(move.duration), move.duration)
        self.loop.follow(sampled, move.duration)

    def move_to(
        self,
        T_base_goal: np.ndarray,
        speed: float,
        angular_speed: float = 0.5,
        q_hint: np.ndarray | None = None,
    ) -> JointMove:
        """Interpolate the grasp frame from the command to T_base_goal and stream it."""
        move = interpolated_move(
            self.robot, self.loop.command.q, T_base_goal, speed, angular_speed, q_hint
        )
        self.move(move)
        return move

    def hold(self, duration: float) -> None:
        """Keep the commanded position for `duration` [s]."""
        self.loop.hold(duration)

    def until(self, done: Callable[[], bool], timeout: float) -> bool:
        """Hold until done() or `timeout` [s]."""
        return self.loop.until(done, timeout)

    def use_world(self, name: str, opening: float) -> None:
        """Check the command against collision world `name` with fingers `opening` [m] apart from centre."""
        self.loop.world = self.worlds[name]
        self.loop.opening = opening

    @property
    def opening(self) -> float:
        """The finger opening [m] the loop's collision checks use."""
        return self.loop.opening

    def collides(self, world: str, q: np.ndarray, opening: float = 0.0) -> bool:
        """q (n,) with the fingers `opening` [m] hits world `world` (no pivot)."""
        return self.worlds[world].in_collision(self.robot.full_q(q, 0.0, opening))

    # -- controller slot and gripper --------------------------------------------------------------
    @property
    def controller(self) -> GraspController | None:
        """The installed grasp controller (None until the fingers closed)."""
        return self.loop.controller

    def install_controller(self, controller: GraspController) -> None:
        """Run `controller` every sample; a drop now ends the job."""
        self.loop.controller, self.loop.holding = controller, True

    def remove_controller(self) -> None:
        """No grasp control; nothing held."""
        self.loop.controller, self.loop.holding = None, False

    def command_grasp_force(self, f_n: float) -> None:
        """Grasp-force set-point [N]."""
        self.backend.command_grasp_force(f_n)

    def command_gripper_velocity(self, velocity: float) -> None:
        """Finger velocity [m/s], > 0 opens."""
        self.backend.command_gripper_velocity(velocity)

    # -- sensors ----------------------------------------------------------------------------------
    def time(self) -> float:
        """Backend clock [s]."""
        return self.backend.time()

    def joint_state(self) -> JointState:
        """Measured arm joint state."""
        return self.backend.joint_state()

    def gripper_state(self) -> GripperState:
        """Measured opening and force."""
        return self.backend.gripper_state()

    def finger_wrench(self, finger: str) -> FingerWrench:
        """Latest tactile sample of `finger`."""
        return self.backend.finger_wrench(finger)

    def T_grasp_finger(self, finger: str) -> np.ndarray:
        """The finger's sensor frame in the grasp frame (4, 4)."""
        return self.backend.T_grasp_finger(finger)

    def rgbd(self) -> RGBDImage:
        """Latest eye-in-hand RGB-D frame."""
        image = self.backend.rgbd()
        self.last_frame = (self.backend.time(), image)
        return image

    def record_keypoints(self, pixels: np.ndarray) -> None:
        """Keep the last frame with its matched points (k, 2) [px], both at half resolution, at
        most one every KEYPOINT_PERIOD [s]: a servo matches at 10 Hz, a recording needs fewer."""
        kept = self.trace.keypoints
        if self.last_frame is None:
            return
        time, image = self.last_frame
        if kept and time - kept[-1][0] < KEYPOINT_PERIOD:
            return
        kept.append((time, half_resolution(image), np.asarray(pixels, float).reshape(-1, 2) / 2))

    def events(self) -> list[BackendEvent]:
        """Backend events since the start."""
        return self.backend.events()

    # -- engine side (not part of the stage contract) ---------------------------------------------
    def correct_object_pose(self, T_base_object: np.ndarray) -> None:
        """A better estimate of the product's pose (visual servoing): the free world's box moves with it."""
        self.T_base_object = np.asarray(T_base_object, float)
        checking_free = self.loop.world is self.worlds.get("free")
        resting = resting_box(self.product, self.T_base_object)
        self.worlds["free"] = World(self.robot, [*self.obstacles, resting])
        if checking_free:
            self.loop.world = self.worlds["free"]

    def use_grasp(self, grasp: Grasp, held: HeldObject, opening: float, plan: GraspAttempt) -> None:
        """Go on with another grasp of the product (the 4.5 fallback after the servo): its held
        object in the holding world, its approach opening [m] and its planned chain."""
        self.grasp, self.held, self.approach_opening, self.plan = grasp, held, opening, plan
        self.worlds["holding"] = self.worlds["holding"].with_held(checked(held))
        self.use_world("free", opening)

    def record_inspection(self, inspection: Inspection) -> None:
        """Keep a placement inspection of the job."""
        self.inspections.append(inspection)

    def add_metric(self, key: str, value: Any) -> None:
        """A metric of the job; list-valued keys accumulate."""
        self.metrics.setdefault(key, []).append(value)
