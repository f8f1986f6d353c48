"""What one job's execution did, sample by sample: commanded and measured joints, grasp signals, stages."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from runner.api.observations import FingerWrench, RGBDImage
from runner.execution.grasp_controller import GraspSample

GRASP_SIGNALS = GraspSample._fields  # f_t, tau_n, f_nd, f_n, c_tilde, omega_hat, modality


@dataclass
class StageSpan:
    """One stage's time span [s] (backend clock) and wall time [s]."""

    name: str
    skill: str
    start: float
    end: float = float("nan")
    wall: float = float("nan")
    status: str = "running"


@dataclass
class ExecutionTrace:
    """Per tactile sample: t [s], q commanded / measured (n,) [rad], pivot [rad], grasp signals."""

    t: list[float] = field(default_factory=list)
    q_cmd: list[np.ndarray] = field(default_factory=list)
    q_meas: list[np.ndarray] = field(default_factory=list)
    pivot: list[float] = field(default_factory=list)
    stage: list[int] = field(default_factory=list)
    grasp_t: list[float] = field(default_factory=list)
    grasp: list[GraspSample] = field(default_factory=list)
    stages: list[StageSpan] = field(default_factory=list)
    images: list[tuple[float, RGBDImage]] = field(default_factory=list)  # half resolution
    keypoints: list[tuple[float, RGBDImage, np.ndarray]] = field(
        default_factory=list
    )  # t, the frame (half resolution), the matched points on it (k, 2) [px]
    wrenches: list[tuple[float, dict[str, tuple[np.ndarray, np.ndarray]]]] = field(
        default_factory=list
    )  # per grasp step: t, finger -> (force (3,) [N] in its sensor frame, T_grasp_finger (4, 4))
    width: list[float] = field(default_factory=list)  # per grasp step: pad opening [m]
    objects: list[tuple[float, str, np.ndarray, np.ndarray]] = field(
        default_factory=list
    )  # t, name, T, size

    def add(self, t: float, q_cmd: np.ndarray, q_meas: np.ndarray, pivot: float) -> None:
        """One sample of the arm."""
        self.t.append(t)
        self.q_cmd.append(np.array(q_cmd, float))
        self.q_meas.append(np.array(q_meas, float))
        self.pivot.append(pivot)
        self.stage.append(len(self.stages) - 1)

    def add_grasp(self, t: float, sample: GraspSample) -> None:
        """One grasp-controller step."""
        self.grasp_t.append(t)
        self.grasp.append(sample)

    def add_pads(
        self,
        t: float,
        pads: tuple[tuple[FingerWrench, np.ndarray], tuple[FingerWrench, np.ndarray]],
        width: float,
    ) -> None:
        """The pads at one grasp step: (left, right), each wrench with its sensor frame in the grasp
        frame, and the opening between them [m]."""
        (left, T_left), (right, T_right) = pads
        forces = {"left": (left.force.copy(), T_left), "right": (right.force.copy(), T_right)}
        self.wrenches.append((t, forces))
        self.width.append(width)

    def finger_position(self, t: np.ndarray, open_position: float) -> np.ndarray:
        """Each finger joint's position [m] (half the opening) at times t (m,) [s]: from the
        measured opening while the grasp controller ran, open_position [m] before and after."""
        grasp_t = np.array([w[0] for w in self.wrenches])
        position = np.full(len(t), open_position)
        if len(grasp_t):
            inside = (t >= grasp_t[0]) & (t <= grasp_t[-1])
            position[inside] = np.interp(t[inside], grasp_t, np.asarray(self.width) / 2)
        return position

    def signal(
        self, name: str, start: float = -np.inf, end: float = np.inf
    ) -> tuple[np.ndarray, np.ndarray]:
        """(t, values) of one grasp signal (a GraspSample field) within [start, end] [s]."""
        t = np.asarray(self.grasp_t)
        column = GRASP_SIGNALS.index(name)
        v = np.array([s[column] for s in self.grasp], float) if self.grasp else np.zeros(0)
        keep = (t >= start) & (t <= end)
        return t[keep], v[keep]

    def integral(self, name: str, start: float, end: float) -> float:
        """∫ signal dt over [start, end] [signal unit · s] (trapezoid)."""
        t, v = self.signal(name, start, end)
        return float(np.trapezoid(v, t)) if len(t) > 1 else 0.0
