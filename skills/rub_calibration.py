"""`shelfbot calibrate NAME`: μ and β_A of a product from a translational rub, appendix B.2 (B.3)–(B.5).

The fingers grip the fixed product (a rig holds it) and translate along it at a few constant
speeds, back and forth, resting after each stroke. Per finger (the symmetric contact of
(B.6)–(B.8)) the friction while sliding is f_tf = μ f_n + β_A π ρ² v_t (B.3); μ and β_A are
its intercept and slope over every speed, in least squares
(skills.contact.identification.fit_rub_sliding): the v_t → 0 limit that (B.4) reads at rest,
without the stiction relaxation a rest adds.

The backend holds the product through the contract (`runner.api.backend.RubbingBackend`): the
simulator with its vise, a real cell with a clamp; this module never builds one itself.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import NamedTuple

import numpy as np
import pinocchio as pin

from runner.api import (
    FINGERS,
    Backend,
    RubbingBackend,
    RubRig,
    ToolSkill,
    pad_wrench_on_object,
    skill,
)
from runner.api.robot_model import Robot
from skills.catalog import RubCalibrationParams
from skills.contact import RubFit, combine_fingers, fit_rub_sliding
from skills.exceptions import NoRubRigError
from skills.friction_yaml import FrictionRewrite, rewrite_friction
from skills.servo.frame_velocity import frame_jacobian, limited_joint_velocity

SAMPLE_EVERY = 2  # control ticks per recorded sample: the tactile rate (500 Hz at 1 ms ticks)
TRANSLATION_X = np.array(
    [1.0, 0, 0, 0, 0, 0]
)  # the translational rub: along the grasp x (approach)


@dataclass(frozen=True)
class RubSettings:
    """f_n [N] per pad; rub speeds [m/s]; stroke length [m]; rest after each stroke [s]; the
    fraction of a stroke (a rest) before its samples count as steady sliding (as at rest); tick [s]."""

    f_n: float = 5.0
    speeds: tuple[float, ...] = (0.01, 0.02, 0.035, 0.05)
    stroke: float = 0.008
    rest: float = 0.3
    settle_fraction: float = 0.5
    tick: float = 1e-3


class RubRecord(NamedTuple):
    """Per-finger samples of a rub, shapes (K,): time [s], f_t [N], f_n [N], robot speed v_t along
    the rub's axis [m/s or rad/s], the phase: +k while sliding in stroke k (1-based) after it
    settled, -k at rest after it, 0 else; tau_n [N m] about the grasp axis."""

    time: np.ndarray
    f_t: np.ndarray
    f_n: np.ndarray
    v_t: np.ndarray
    phase: np.ndarray
    tau_n: np.ndarray


class _Recorder:
    """Collects per-finger samples during a rub (owned by one translational_rub call)."""

    def __init__(self) -> None:
        self.rows: list[tuple[float, float, float, float, int, float]] = []

    def sample(self, backend, v_t: float, phase: int) -> None:
        parts = [
            pad_wrench_on_object(backend.finger_wrench(f), backend.T_grasp_finger(f))
            for f in FINGERS
        ]
        w = combine_fingers(parts[0][0], parts[0][1], parts[1][0], parts[1][1]).per_finger()
        self.rows.append((backend.time(), w.f_t, w.f_n, v_t, phase, w.tau_n))

    def record(self) -> RubRecord:
        a = np.array(self.rows, dtype=float).reshape(-1, 6)
        return RubRecord(a[:, 0], a[:, 1], a[:, 2], a[:, 3], a[:, 4].astype(int), a[:, 5])


def _grasp_speed(backend, robot: Robot, frame: str, axis: np.ndarray) -> float:
    """The grasp frame's twist (LOCAL) along `axis` (6,) [m/s or rad/s], from the measured joint rates."""
    state = backend.joint_state()
    J = frame_jacobian(robot, state.position, frame, pin.LOCAL)
    return float(axis @ (J @ state.velocity))


class RubStream:
    """One rub on a backend: the streamed set-point and the samples (owned by one rub call:
    translational_rub here, torsional_rub in skills.torsional_rub)."""

    def __init__(
        self,
        backend,
        robot: Robot,
        rig: RubRig,
        settings: RubSettings,
        frame: str,
        axis: np.ndarray = TRANSLATION_X,
    ) -> None:
        self.backend, self.robot, self.rig, self.settings, self.frame = (
            backend,
            robot,
            rig,
            settings,
            frame,
        )
        self.axis = axis  # the rub's direction in the grasp twist (6,), LOCAL
        self.recorder = _Recorder()
        self.q_cmd = backend.joint_state().position.copy()

    def stream(self, twist: np.ndarray, duration: float, phase: int) -> None:
        """The grasp-frame twist (6,) (LOCAL) for `duration` [s]; samples labelled `phase` once settled."""
        s, robot = self.settings, self.robot
        ticks = max(1, round(duration / s.tick))
        for i in range(ticks):
            J = frame_jacobian(robot, self.q_cmd, self.frame, pin.LOCAL)
            self.q_cmd = (
                self.q_cmd
                + limited_joint_velocity(J, twist, self.q_cmd, robot.lower, robot.upper, s.tick)
                * s.tick
            )
            self.backend.command_joint_positions(self.q_cmd)
            self.rig.hold()
            self.backend.advance(s.tick)
            if i % SAMPLE_EVERY == 0:
                speed = abs(_grasp_speed(self.backend, robot, self.frame, self.axis))
                self.recorder.sample(
                    self.backend, speed, phase if i >= s.settle_fraction * ticks else 0
                )


def translational_rub(
    backend,
    robot: Robot,
    rig: RubRig,
    settings: RubSettings = RubSettings(),
    frame: str | None = None,
) -> RubRecord:
    """Grip, then one stroke per speed along the grasp x (approach) axis, alternating sign, each followed by a rest."""
    rig.grip(settings.f_n)
    rub = RubStream(backend, robot, rig, settings, robot.grasp_frame if frame is None else frame)
    rub.stream(np.zeros(6), settings.rest, 0)
    for k, speed in enumerate(settings.speeds, start=1):
        twist = np.zeros(6)
        twist[0] = speed if k % 2 else -speed  # back and forth: the pads stay on the gripped face
        rub.stream(twist, settings.stroke / speed, k)
        rub.stream(np.zeros(6), settings.rest, -k)
    return rub.recorder.record()


def estimate_friction(record: RubRecord, delta: float, gamma: float) -> RubFit:
    """μ and β_A from the settled strokes by (B.3) in least squares over every speed.

    delta [m/N^γ], gamma [-]: the pad's radius model ρ = δ f_n^γ (2.24), from the cell's `pad:`.
    """
    # (B.4) reads f_tf "at the end of the translational motion, when v_t = 0". What the pads hold
    # at rest is the stiction the stroke left, and it relaxes as the viscous load vanishes: on the
    # simulator 2-3 % under mu f_n, so mu read there came out low (and beta_A, fitted with it by
    # (B.5), high), enough to move the observer's peak (3.4.1) by 20 %. The sliding samples of
    # several speeds give mu as the intercept of (B.3) at v_t = 0 instead, with beta_A its slope.
    sliding = record.phase > 0
    return fit_rub_sliding(
        record.f_t[sliding], record.f_n[sliding], record.v_t[sliding], delta, gamma
    )


class Calibration(NamedTuple):
    """The fit, and the rub it came from."""

    fit: RubFit
    record: RubRecord


def calibrate_on(
    backend: Backend, cell, product, grasp: str | None = None, settings: RubSettings = RubSettings()
) -> Calibration:
    """The rub of appendix B.2 on a connected `backend`, in the product's `grasp` (default: its first).

    The backend steps its clock by settings.tick [s]; its rig holds the product.
    """
    robot, rig = held_in_rig(backend, cell, product, grasp)
    record = translational_rub(backend, robot, rig, settings, cell.robot.grasp_frame)
    return Calibration(estimate_friction(record, cell.pad.delta, cell.pad.gamma), record)


def held_in_rig(backend: Backend, cell, product, grasp: str | None) -> tuple[Robot, RubRig]:
    """The cell's robot and the backend's rig holding `product` in `grasp` (default: its first);
    NoRubRigError when the backend has no rig."""
    if not isinstance(backend, RubbingBackend):
        raise NoRubRigError(backend)
    chosen = product.grasp(grasp) if grasp else product.grasps[0]
    return Robot.from_cell(cell), backend.rub_rig(product, chosen.pose.matrix())


class ProductCalibration(NamedTuple):
    """What `shelfbot calibrate NAME` shows and writes: the rub's fit and record, the file change."""

    calibration: Calibration
    rewrite: FrictionRewrite

    @property
    def mu(self) -> float:
        """The fitted Coulomb coefficient μ (B.4) [-]."""
        return self.calibration.fit.mu

    @property
    def beta_A(self) -> float:
        """The fitted viscous coefficient β_A (B.5) [N s/m³]."""
        return self.calibration.fit.beta_A

    def diff(self) -> str:
        """The unified diff of the product's YAML ('' when unchanged)."""
        return self.rewrite.diff()

    def write(self) -> None:
        """Write the new μ and β_A into the product's YAML."""
        self.rewrite.write()


def calibrate_product(
    backend: Backend,
    cell,
    product,
    product_yaml: Path,
    grasp: str | None = None,
    settings: RubSettings = RubSettings(),
) -> ProductCalibration:
    """Rub the product on `backend` and prepare (not write) its YAML with the new μ and β_A.

    Show `result.rewrite.diff()`, then `result.rewrite.write()` once the user agreed.
    """
    calibration = calibrate_on(backend, cell, product, grasp, settings)
    return ProductCalibration(
        calibration, rewrite_friction(product_yaml, calibration.fit.mu, calibration.fit.beta_A)
    )


@skill("rub_calibration", role="tool")
class RubCalibration(ToolSkill):
    """Translational rub of appendix B.2: μ (B.4) and β_A (B.5) of a product, written back to its YAML."""

    Params = RubCalibrationParams

    def __init__(self, params: RubCalibration.Params | None = None) -> None:
        super().__init__(params or RubCalibration.Params())

    def settings(self) -> RubSettings:
        """The rub's RubSettings from the parameters."""
        p = self.params
        return RubSettings(f_n=p.f_n, speeds=tuple(p.speeds), stroke=p.stroke, rest=p.rest)

    def calibrate(self, backend: Backend, cell, product, product_yaml: Path) -> ProductCalibration:
        """calibrate_product with these parameters on a connected `backend` (a RubbingBackend)."""
        return calibrate_product(
            backend, cell, product, product_yaml, self.params.grasp, self.settings()
        )
