"""What a stage skill may read and do: the `StageContext` the executor hands to `run(ctx)`.

It is deliberately slim: read-only facts of the job, motions streamed through the executor's
control loop (so its collision, fault and drop checks apply to every set-point), the
grasp-controller slot, the gripper, typed sensor readings, and the job's metrics. A stage never
holds the control loop, the execution trace or the backend itself.

Frames and units: poses T_base_* are in the robot base frame (the planner's), T_world_* in the
cell's world frame; SI units, radians; times are backend clock time [s].
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any, Protocol, runtime_checkable

import numpy as np
from pydantic import BaseModel

from runner.api.observations import BackendEvent, FingerWrench, GripperState, JointState, RGBDImage

if TYPE_CHECKING:
    from runner.config.cell import CellConfig
    from runner.config.object import Grasp, ObjectConfig
    from runner.config.task import Job, TaskConfig
    from runner.execution.grasp_controller import GraspController
    from runner.execution.joint_reference import CommandState, PlannedPath, Reference
    from runner.execution.placement_record import Inspection
    from runner.execution.timed_cartesian_move import JointMove
    from runner.planning.task_plan import RequestResult
    from runner.robot import Robot
    from runner.world import HeldObject


@runtime_checkable
class StageContext(Protocol):
    """One job's execution as a stage sees it (see the module docstring)."""

    # -- read-only facts of the job ------------------------------------------------------------
    @property
    def stage(self) -> str:
        """The stage's name in the pipeline."""
        ...

    @property
    def params(self) -> BaseModel:
        """The stage's validated parameters (an instance of the skill's Params)."""
        ...

    @property
    def cell(self) -> CellConfig:
        """The cell: robot (URDF, frames, base), gripper, pad, camera, fixtures."""
        ...

    @property
    def robot(self) -> Robot:
        """The controller's kinematic model of the cell's arm (runner.api.robot_model.Robot)."""
        ...

    @property
    def task(self) -> TaskConfig:
        """The task (its planner settings: lift height, clearances)."""
        ...

    @property
    def job(self) -> Job:
        """The job being executed: product, pick and place targets."""
        ...

    @property
    def product(self) -> ObjectConfig:
        """The product being handled (its controller-side parameters)."""
        ...

    @property
    def grasp(self) -> Grasp:
        """The planned grasp being executed (its pose, pre-grasp, reference view)."""
        ...

    @property
    def held(self) -> HeldObject:
        """The product as held in the grasp: half opening [m], CoM in the grasp frame [m]."""
        ...

    @property
    def T_base_object(self) -> np.ndarray:
        """The current estimate of the product's pose (4, 4), corrected by a stage's result."""
        ...

    def request(self, name: str) -> RequestResult:
        """The planned request R_i (R1..R5) of the chosen grasp; UnknownRequestError lists them."""
        ...

    def T_base_grasp(self) -> np.ndarray:
        """The grasp frame at the commanded configuration (4, 4)."""
        ...

    # -- the commanded arm and its motions --------------------------------------------------------
    @property
    def command(self) -> CommandState:
        """The arm's commanded state (q [rad], qd [rad/s], qdd [rad/s²]), shapes (n,)."""
        ...

    @property
    def period(self) -> float:
        """The control loop's current sample period [s]."""
        ...

    def step(self, setpoint: Reference | CommandState) -> None:
        """Stream one set-point and let one period pass, checks and grasp controller included."""
        ...

    def follow(
        self, reference: Callable[[float], Reference | CommandState], duration: float
    ) -> None:
        """Stream reference(τ) for τ from one period to `duration` [s]."""
        ...

    def play(
        self, path: PlannedPath, reference: Callable[[float], Reference], duration: float
    ) -> None:
        """Stream a planned path's reference(τ) for τ in [0, duration] [s], segment by segment,
        switching the controller's modality and checking each pivot when it ends."""
        ...

    def move(self, move: JointMove) -> None:
        """Stream a timed joint move (an interpolated Cartesian move, runner.api.motion)."""
        ...

    def move_to(
        self,
        T_base_goal: np.ndarray,
        speed: float,
        angular_speed: float = 0.5,
        q_hint: np.ndarray | None = None,
    ) -> JointMove:
        """The grasp frame moved from the command to T_base_goal (4, 4) in a straight line and by
        slerp at speed [m/s], angular_speed [rad/s]; returns the streamed move."""
        ...

    def hold(self, duration: float) -> None:
        """Keep the commanded position for `duration` [s]."""
        ...

    def until(self, done: Callable[[], bool], timeout: float) -> bool:
        """Hold position until done() or `timeout` [s]; returns done()."""
        ...

    def use_world(self, name: str, opening: float) -> None:
        """Check the command against collision world `name` ("free", "holding", "placed"), the
        fingers `opening` [m] apart from the grasp centre."""
        ...

    @property
    def opening(self) -> float:
        """The finger opening [m] from the grasp centre the collision checks use now."""
        ...

    def collides(self, world: str, q: np.ndarray, opening: float = 0.0) -> bool:
        """Arm configuration q (n,) [rad] with the fingers `opening` [m] hits collision world `world`."""
        ...

    # -- the grasp controller slot and the gripper ------------------------------------------------
    @property
    def controller(self) -> GraspController | None:
        """The installed grasp controller (None until the fingers closed)."""
        ...

    def install_controller(self, controller: GraspController) -> None:
        """Run `controller` on every sample from now on; the product counts as held (a drop fails)."""
        ...

    def remove_controller(self) -> None:
        """Stop grasp control; the product no longer counts as held."""
        ...

    def command_grasp_force(self, f_n: float) -> None:
        """Grasp-force set-point [N] (while no controller is installed)."""
        ...

    def command_gripper_velocity(self, velocity: float) -> None:
        """Open (>0) or close (<0) the fingers at `velocity` [m/s]."""
        ...

    # -- sensors (typed observations) ---------------------------------------------------------------
    def time(self) -> float:
        """Backend clock [s]."""
        ...

    def joint_state(self) -> JointState:
        """The measured arm joint state."""
        ...

    def gripper_state(self) -> GripperState:
        """The measured opening and grasp force."""
        ...

    def finger_wrench(self, finger: str) -> FingerWrench:
        """The latest sample of the tactile sensor of `finger` ("left" or "right")."""
        ...

    def T_grasp_finger(self, finger: str) -> np.ndarray:
        """The finger's sensor frame in the grasp frame (4, 4)."""
        ...

    def rgbd(self) -> RGBDImage:
        """The latest eye-in-hand RGB-D frame."""
        ...

    def events(self) -> list[BackendEvent]:
        """What the backend observed since the start (drops, placements, pushes), oldest first."""
        ...

    def record_keypoints(self, pixels: np.ndarray) -> None:
        """The image points [px] (k, 2) a skill matched in the last `rgbd()` frame: the recording
        draws them on that frame (at most a few frames a second are kept)."""
        ...

    # -- placement inspections and metrics -----------------------------------------------------------
    @property
    def inspections(self) -> Sequence[Inspection]:
        """The job's placement inspections so far, oldest first (runner.api.failures.Inspection)."""
        ...

    def record_inspection(self, inspection: Inspection) -> None:
        """Keep what the camera saw of a placement or push and its verdict (the run reports it,
        with the simulator's truth beside it when the backend has one)."""
        ...

    def add_metric(self, key: str, value: Any) -> None:
        """A metric of the job beyond the stage's result; values of one key accumulate in a list."""
        ...
