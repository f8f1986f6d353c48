"""Visual servoing in a stage: runs of (4.7) streamed as joint set-points at the camera rate (4.3.1).

Every set-point goes through the stage context (the executor's control loop), so the loop's
collision, fault and drop checks apply to the servo as to any other motion.

The thesis executes the servo "three times in a row" because a far first view may match too
few keypoints; each run here re-detects and re-matches on every frame, and ends at the
tolerance (converged), when it stalls, when keypoints stay lost, or at its timeout. The object
pose follows from the last relative pose of the views: T_world_object =
T_world_camera · T_current_reference · (T_object_camera at the pre-grasp)⁻¹.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from runner.api import StageContext
from runner.api.motion import CommandState
from runner.api.robot_model import Robot
from skills.servo.exceptions import ServoNotConvergedError, TooFewKeypointsError
from skills.servo.frame_velocity import frame_jacobian, limited_joint_velocity
from skills.servo.point_servo import PointServo, PointServoSettings, ServoStep
from skills.servo.reference_view import ReferenceView

SETTLED_RATE = 0.01  # [rad/s] the arm has reached the rough pre-grasp when every joint is slower
SETTLE_TIMEOUT = 2.0  # [s] longest wait for it
LOST_FRAMES = 5  # consecutive frames without enough keypoints that end a run
STALL_TIME = 1.5  # [s] a run without a 2 % better error has stalled
STALL_GAIN = 0.98


@dataclass(frozen=True, eq=False)
class ServoResult:
    """Outcome of the servo: converged, runs used, final feature error [m], per-frame error [m] (k,)
    and twist (k, 6) histories, T_world_object estimate (4, 4) (None if never matched), last
    keypoint count, duration [s] of backend time, failure kind (None, too_few_keypoints, servo_not_converged)."""

    converged: bool
    runs: int
    final_error: float
    error_history: np.ndarray
    twist_history: np.ndarray
    T_world_object: np.ndarray | None
    keypoints: int
    duration: float
    failure: str | None = None

    def __str__(self) -> str:
        state = "converged" if self.converged else f"failed ({self.failure})"
        return (
            f"visual servo {state} in {self.runs} run(s), {len(self.error_history)} frames, "
            f"final error {self.final_error * 1e3:.2f} mm, {self.keypoints} keypoints"
        )

    @property
    def metrics(self) -> dict:
        """The numbers a run report keeps: runs, final error [m], frames, keypoints, duration [s]."""
        return {
            "converged": self.converged,
            "runs": self.runs,
            "final_error": self.final_error,
            "frames": len(self.error_history),
            "keypoints": self.keypoints,
            "duration": self.duration,
        }


@dataclass
class _Log:
    """What the runs saw, frame by frame (owned by one servo_to_pregrasp call)."""

    errors: list[float] = field(default_factory=list)
    twists: list[np.ndarray] = field(default_factory=list)
    last: ServoStep | None = None
    T_world_camera: np.ndarray | None = None  # where the camera was for `last` with a pose

    def add(self, step: ServoStep, T_world_camera: np.ndarray) -> None:
        self.errors.append(step.error)
        self.twists.append(step.twist)
        if step.T_current_reference is not None:
            self.last, self.T_world_camera = step, T_world_camera


class RunEnd(NamedTuple):
    """How one run ended: converged, and the keypoints of its last frame."""

    converged: bool
    keypoints: int


@dataclass
class _Session:
    """One servo_to_pregrasp call: the stage it moves the arm through, its models, what it logged."""

    ctx: StageContext
    robot: Robot
    servo: PointServo
    params: object  # VisualServo.Params
    camera_frame: str
    period: float  # [s] servo loop period, whole camera frames
    T_world_base: np.ndarray
    log: _Log = field(default_factory=_Log)

    def settle(self) -> None:
        """Let the arm come to rest on the set-point R1 left (4.3.1: the servo starts "when the robot
        has reached the rough pre-grasp pose"): starting on a moving arm re-targets it mid-motion."""
        ctx = self.ctx
        deadline = ctx.time() + SETTLE_TIMEOUT
        ctx.hold(self.period)  # a set-point given just now has the arm moving one period later
        while ctx.time() < deadline and np.max(np.abs(ctx.joint_state().velocity)) > SETTLED_RATE:
            ctx.hold(self.period)

    def run(self) -> RunEnd:
        """One run: stream q_cmd += q̇ T at the loop period T until it ends (see the module text)."""
        ctx, params = self.ctx, self.params
        q_cmd = ctx.joint_state().position.copy()
        start = best_time = ctx.time()
        lost, best, step = 0, np.inf, None
        while ctx.time() - start < params.timeout and ctx.time() - best_time < STALL_TIME:
            step = self._observe()
            if step.T_current_reference is None:
                lost += 1
                if lost >= LOST_FRAMES:
                    break
                ctx.hold(self.period)
            elif step.error < params.tolerance:
                return RunEnd(True, step.keypoints)
            else:
                lost = 0
                if step.error < STALL_GAIN * best:
                    best, best_time = step.error, ctx.time()
                q_cmd = self._command(q_cmd, step.twist)
        ctx.step(CommandState.at_rest(ctx.joint_state().position))  # stop where the run ended
        return RunEnd(False, 0 if step is None else step.keypoints)

    def _observe(self) -> ServoStep:
        """A servo step on the latest frame, logged with the camera pose it was taken from."""
        q = self.ctx.joint_state().position
        step = self.servo.step(self.ctx.rgbd())
        if len(step.pixels):
            self.ctx.record_keypoints(step.pixels)
        self.log.add(
            step, self.T_world_base @ self.robot.frame_pose(self.robot.full_q(q), self.camera_frame)
        )
        return step

    def _command(self, q_cmd: np.ndarray, twist: np.ndarray) -> np.ndarray:
        """The next joint set-point (n,) [rad] for the camera twist (6,), within the joint limits,
        streamed through the stage for one servo period."""
        robot = self.robot
        J = frame_jacobian(robot, q_cmd, self.camera_frame)
        q_next = (
            q_cmd
            + limited_joint_velocity(J, twist, q_cmd, robot.lower, robot.upper, self.period)
            * self.period
        )
        setpoint = CommandState.at_rest(q_next)
        self.ctx.follow(lambda _: setpoint, self.period)
        return q_next


def loop_period(camera_rate: float, servo_rate: float) -> float:
    """Servo loop period [s]: a whole number of camera frame periods (rates [Hz]), the nearest to the
    servo rate and never shorter than one frame, so that each loop works on a fresh frame.

    ViSP's keypoint servo acts on the latest frame at the rate its detection and matching allow
    (4.3.1 gives none); the exponential decay of (4.7) depends on λ, not on the loop rate, as
    long as λ T stays small (0.08 at λ = 0.8 [1/s], T = 0.1 s).
    """
    return max(1, round(camera_rate / servo_rate)) / camera_rate


def servo_to_pregrasp(
    ctx: StageContext,
    robot: Robot,
    reference: ReferenceView,
    params,
    camera_frame: str | None = None,
    period: float = 1.0 / 30.0,
    T_world_base: np.ndarray | None = None,
    seed: int = 0,
) -> ServoResult:
    """Up to params.runs servo runs onto the reference view (4.3.1), streamed through `ctx`.

    params: VisualServo.Params (gain [1/s], runs, tolerance [m], timeout [s] per run,
    min_keypoints); camera_frame: the camera's URDF frame (default: the robot spec's);
    period [s]: the servo loop period (see loop_period); T_world_base (4, 4): the robot base
    in the world (identity by default), so that T_world_object is in the world frame.
    """
    T_world_base = np.eye(4) if T_world_base is None else np.asarray(T_world_base)
    camera_frame = robot.spec.camera_frame if camera_frame is None else camera_frame
    settings = PointServoSettings(gain=params.gain, min_keypoints=params.min_keypoints)
    session = _Session(
        ctx,
        robot,
        PointServo(reference, settings, seed),
        params,
        camera_frame,
        period,
        T_world_base,
    )
    start, end, runs = ctx.time(), RunEnd(False, 0), 0
    session.settle()
    while runs < params.runs and not end.converged:
        runs += 1
        end = session.run()
    return _result(end, runs, session.log, reference, ctx.time() - start, params)


def _result(
    end: RunEnd, runs: int, log: _Log, reference: ReferenceView, duration: float, params
) -> ServoResult:
    T_world_object = None
    if log.last is not None:
        T_world_reference = log.T_world_camera @ log.last.T_current_reference
        T_world_object = T_world_reference @ np.linalg.inv(reference.T_object_camera)
    final = log.last.error if log.last is not None else float("nan")
    failure = None
    if not end.converged:
        failure = (
            "too_few_keypoints" if end.keypoints < params.min_keypoints else "servo_not_converged"
        )
    return ServoResult(
        end.converged,
        runs,
        final,
        np.array(log.errors),
        np.array(log.twists).reshape(-1, 6),
        T_world_object,
        end.keypoints,
        duration,
        failure,
    )


def raise_for_failure(result: ServoResult, params) -> ServoResult:
    """The result when converged, else its named error: TooFewKeypointsError or ServoNotConvergedError."""
    if result.failure == "too_few_keypoints":
        raise TooFewKeypointsError(result.keypoints, params.min_keypoints, result.runs)
    if result.failure is not None:
        raise ServoNotConvergedError(result.final_error, params.tolerance, result.runs)
    return result
