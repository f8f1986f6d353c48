"""The typed observations a backend returns: joint states, finger wrenches, gripper, RGB-D, events.

Part of the contract (`runner.api`) that skills and backends import. Conventions:

- SI units, radians; timestamps are backend clock time [s] from `Backend.time()`.
- Finger wrenches are what the object applies to each pad, in that finger's sensor
  frame `tactile_<finger>`: origin at the pad centre, z along the normal load (from the
  object into the pad, so f_z = f_n > 0), x along the grasp frame's x (approach).
  `Backend.T_grasp_finger(name)` gives that frame in the grasp frame.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

FINGERS: tuple[str, str] = ("left", "right")


@dataclass(frozen=True)
class JointState:
    """Arm joint positions [rad], velocities [rad/s] at `timestamp` [s]. Shapes (n,)."""

    names: tuple[str, ...]
    position: np.ndarray
    velocity: np.ndarray
    timestamp: float


@dataclass(frozen=True)
class FingerWrench:
    """6-axis wrench on one fingertip pad, expressed in `frame` at its origin.

    force [N] shape (3,), torque [N m] shape (3,), timestamp [s].
    """

    force: np.ndarray
    torque: np.ndarray
    frame: str
    timestamp: float

    @property
    def f_n(self) -> float:
        """Normal load [N] (z-component, positive when pressed)."""
        return float(self.force[2])

    @property
    def f_t(self) -> np.ndarray:
        """Tangential load [N] in the pad plane. Shape (2,)."""
        return self.force[:2]

    @property
    def tau_n(self) -> float:
        """Torsional moment about the pad normal [N m]."""
        return float(self.torque[2])


@dataclass(frozen=True)
class WristWrench:
    """6-axis wrench of a wrist force/torque sensor in `frame`; force [N], torque [N m], shapes (3,)."""

    force: np.ndarray
    torque: np.ndarray
    frame: str
    timestamp: float


@dataclass(frozen=True)
class GripperState:
    """Opening between the pads `width` [m], measured grasp force `force` [N], finger speed [m/s]."""

    width: float
    force: float
    velocity: float
    timestamp: float


@dataclass(frozen=True)
class Intrinsics:
    """Pinhole intrinsics of an image [px]: fx, fy, cx, cy, width, height."""

    fx: float
    fy: float
    cx: float
    cy: float
    width: int
    height: int

    def matrix(self) -> np.ndarray:
        """Camera matrix K. Shape (3, 3)."""
        return np.array([[self.fx, 0.0, self.cx], [0.0, self.fy, self.cy], [0.0, 0.0, 1.0]])


@dataclass(frozen=True)
class RGBDImage:
    """Colour uint8 (h, w, 3), depth [m] float32 (h, w) (0 = no return), in `frame` (optical)."""

    rgb: np.ndarray
    depth: np.ndarray
    intrinsics: Intrinsics
    frame: str
    timestamp: float


@dataclass(frozen=True)
class BackendEvent:
    """Something the backend observed that the executor must hear about (e.g. a drop)."""

    time: float
    kind: str
    cause: str
    data: dict[str, object] = field(default_factory=dict)  # the event's own details, for the report


def pad_wrench_on_object(
    wrench: FingerWrench, T_grasp_finger: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """What the pad applies to the object (the reaction of `wrench`), in the grasp frame about its origin.

    This is the per-finger input of (B.6)-(B.7): force [N], torque [N m], shapes (3,).
    T_grasp_finger (4,4) from `Backend.T_grasp_finger`.
    """
    (r0, r1, r2), (rx, ry, rz) = T_grasp_finger[:3, :3].tolist(), T_grasp_finger[:3, 3].tolist()
    (fx, fy, fz), (tx, ty, tz) = wrench.force.tolist(), wrench.torque.tolist()
    # Plain floats: for 3-vectors this is several times faster than numpy's small products.
    f = [
        -(r0[0] * fx + r0[1] * fy + r0[2] * fz),
        -(r1[0] * fx + r1[1] * fy + r1[2] * fz),
        -(r2[0] * fx + r2[1] * fy + r2[2] * fz),
    ]
    t = [
        -(r0[0] * tx + r0[1] * ty + r0[2] * tz) + ry * f[2] - rz * f[1],
        -(r1[0] * tx + r1[1] * ty + r1[2] * tz) + rz * f[0] - rx * f[2],
        -(r2[0] * tx + r2[1] * ty + r2[2] * tz) + rx * f[1] - ry * f[0],
    ]
    return np.array(f), np.array(t)


@dataclass(frozen=True)
class BackendFault:
    """A fault the backend is in (an emergency stop, a protective stop, a lost driver): while one is
    reported no command is executed. `kind` names it (e.g. "protective_stop"), `message` says why,
    `time` [s] is when it was raised (backend clock)."""

    kind: str
    message: str
    time: float
