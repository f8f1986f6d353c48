"""The `Backend` protocol the executor and the skills talk to, its lifecycle, and its plugin factory.

Nothing here knows a simulator: a ROS 2 or hardware backend implements the same protocol.
Conventions every backend keeps:

- SI units, radians; timestamps are backend clock time [s] from `Backend.time()`.
- Time passes only through `Backend.advance(duration)` (a simulator integrates, a
  hardware backend sleeps while its drivers run); commands are held in between.
- The grasp force is the squeeze force f_n [N] each pad applies to the object
  (equal on both pads); it is set through the gripper's velocity interface (appendix C).
- Lifecycle: the executor calls `connect()` before the first job, `close()` after the last
  (also when interrupted), `stop()` when a job fails or is interrupted, and reads `fault()`
  on every control sample (a fault ends the job with the named failure "backend_fault").
- Errors are `runner.api.exceptions.BackendError`s (e.g. `rgbd()` without a camera).

A backend plugin is a `BackendFactory`: `factory(cell, seed=...) -> Backend`, registered under
the entry-point group "shelfbot.backends" (`runner.backend_registry`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Protocol, runtime_checkable

import numpy as np

from runner.api.observations import (
    BackendEvent,
    BackendFault,
    FingerWrench,
    GripperState,
    JointState,
    RGBDImage,
)

if TYPE_CHECKING:
    from pathlib import Path

    from runner.config.cell import CellConfig
    from runner.config.object import ObjectConfig


@runtime_checkable
class Backend(Protocol):
    """Arm, force-controlled gripper, two tactile fingers, eye-in-hand RGB-D camera, a clock."""

    joint_names: tuple[str, ...]

    # -- lifecycle ------------------------------------------------------------------------
    def connect(self) -> None:
        """Reach the robot and its drivers; raises BackendConnectionError when it cannot."""
        ...

    def close(self) -> None:
        """Release the robot (halted first); called once, after the last job or an interruption."""
        ...

    def stop(self) -> None:
        """Halt motion now and hold the measured position (arm and fingers)."""
        ...

    def fault(self) -> BackendFault | None:
        """The fault the backend is in, None when it executes commands."""
        ...

    # -- clock, arm, gripper, sensors -------------------------------------------------------

    def time(self) -> float:
        """Backend clock [s]."""
        ...

    def advance(self, duration: float) -> None:
        """Let `duration` [s] pass with the current commands held."""
        ...

    def command_joint_positions(self, q: np.ndarray) -> None:
        """Stream an arm joint position set-point [rad], shape (n,)."""
        ...

    def joint_state(self) -> JointState:
        """Latest arm joint state."""
        ...

    def command_grasp_force(self, f_n: float) -> None:
        """Grasp (squeeze) force set-point [N], reached through the gripper's velocity interface."""
        ...

    def command_gripper_velocity(self, velocity: float) -> None:
        """Open (>0) or close (<0) the pads at `velocity` [m/s]; cancels any force set-point."""
        ...

    def gripper_state(self) -> GripperState:
        """Latest opening and grasp force."""
        ...

    def finger_wrench(self, finger: str) -> FingerWrench:
        """Latest sample of the tactile sensor of `finger` (one of FINGERS)."""
        ...

    def T_grasp_finger(self, finger: str) -> np.ndarray:
        """Pose of the finger's sensor frame in the grasp frame. Shape (4, 4)."""
        ...

    def rgbd(self) -> RGBDImage:
        """Latest eye-in-hand RGB-D frame."""
        ...

    def events(self) -> list[BackendEvent]:
        """Events since the start (drops, failed placements), oldest first."""
        ...


@runtime_checkable
class RecordingBackend(Protocol):
    """A backend that records its own traffic into the run folder and reports on its link (ros2)."""

    def record_into(self, folder: Path) -> None:
        """Record from connect() on into `folder` (the run folder, beside report.json)."""
        ...

    def link_report(self) -> dict[str, object]:
        """What report.json says of the link: loop rate, late ticks, messages, faults."""
        ...


class BackendFactory(Protocol):
    """What a backend plugin registers: builds the backend of a cell (not yet connected)."""

    def __call__(self, cell: CellConfig, seed: int = 0) -> Backend:
        """The backend of `cell` (runner.config.cell.CellConfig); `seed` seeds any randomness."""
        ...


class RubRig(Protocol):
    """What holds a product still between the pads while the fingers rub along it (appendix B.2)."""

    def grip(self, f_n: float) -> None:
        """Close the pads on the fixed product with f_n [N] per pad."""
        ...

    def hold(self) -> None:
        """Keep the product fixed; called on every control tick of the rub."""
        ...


@runtime_checkable
class RubbingBackend(Protocol):
    """A backend that can hold a product for the rub of appendix B.2 (a clamp, or the simulator's vise)."""

    def rub_rig(self, product: ObjectConfig, T_object_grasp: np.ndarray) -> RubRig:
        """The rig holding `product` gripped in the grasp T_object_grasp (4, 4)."""
        ...


@runtime_checkable
class SceneBackend(Protocol):
    """A backend whose scene the runner fills (a simulator): each job's product is put in when it starts.

    A real cell's products are already where they are; it is no SceneBackend.
    """

    def has_product(self, name: str) -> bool:
        """A product of that name is in the scene."""
        ...

    def add_product(self, name: str, product: ObjectConfig, T_world_object: np.ndarray) -> object:
        """Put `product` into the scene at T_world_object (4, 4)."""
        ...
