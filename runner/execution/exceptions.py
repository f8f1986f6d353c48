"""Errors of the executor: named job failures (the run outcome) and misuse of the stage context."""

from __future__ import annotations

from typing import TYPE_CHECKING

from runner.exceptions import ShelfbotError

if TYPE_CHECKING:
    from runner.execution.placement_observation import PlacementObservation


class ExecutionError(ShelfbotError):
    """Root of every execution error."""


class JobFailure(ExecutionError):
    """A job ended without success; `kind` names the failure, `time` [s] is backend time (None if before)."""

    kind = "failed"

    def __init__(self, message: str, time: float | None = None, **data: object) -> None:
        at = f" at t = {time:.2f} s" if time is not None else ""
        super().__init__(f"{self.kind}{at}: {message}")
        self.message = message
        self.time = time
        self.data = dict(data)


class NoPlanFailure(JobFailure):
    """The task/grasp planner found no feasible grasp for the job (4.5)."""

    kind = "no_plan"


class ServoNotConvergedFailure(JobFailure):
    """Visual servoing did not bring the feature error under its tolerance (4.3.1)."""

    kind = "servo_not_converged"


class ObjectDroppedFailure(JobFailure):
    """The held object left the fingers; data carries the backend's cause."""

    kind = "object_dropped"


class BackendFaultFailure(JobFailure):
    """The backend reported a fault (runner.api.observations.BackendFault) during the job; data: its kind."""

    kind = "backend_fault"


class PivotNotHappenedFailure(JobFailure):
    """A pivoting segment ended with the object turned much less than planned."""

    kind = "pivot_not_happened"


class PlacementFailure(JobFailure):
    """Where the product came to rest is not what was asked; `observation` is what the verdict read
    (runner.execution.placement_observation.PlacementObservation), its fields the failure's data."""

    def __init__(self, message: str, time: float | None, observation: PlacementObservation) -> None:
        super().__init__(message, time, **observation.to_dict())
        self.observation = observation


class PlacedOffFacingFailure(PlacementFailure):
    """The product came to rest away from its target facing (or stayed held, or is unseen)."""

    kind = "placed_off_facing"


class PlacedTiltedFailure(PlacementFailure):
    """The product came to rest tilted other than asked (fell over, or leans more than 0.1 rad off the requested tilt)."""

    kind = "placed_tilted"


class CollisionFailure(JobFailure):
    """The commanded trajectory entered the planner's collision world."""

    kind = "collision"


class GraspFailure(JobFailure):
    """Closing the fingers never reached the contact force (nothing between the pads)."""

    kind = "grasp_failed"


class IKFailedFailure(JobFailure):
    """An interpolated move (approach, lift) lost its IK; data: fraction [-], target [m], stage."""

    kind = "ik_failed"


class JointLimitOnLiftFailure(IKFailedFailure):
    """The lift's IK stalled with an arm joint at its limit; data adds joint and margin [rad]."""

    kind = "joint_limit_on_lift"


class HaltedHoldingFailure(JobFailure):
    """An earlier job held its product and stopped (its way back collided): no later job runs,
    nothing opens; data: the job that stopped."""

    kind = "halted_holding"


class NotHomeFailure(JobFailure):
    """The arm did not get back home after an earlier job and homing again failed: the job's R1,
    planned from home (4.5), cannot start; data: the earlier job and both homing errors."""

    kind = "not_home"


FAILURE_KINDS: tuple[type[JobFailure], ...] = (
    NoPlanFailure,
    ServoNotConvergedFailure,
    ObjectDroppedFailure,
    PivotNotHappenedFailure,
    PlacedOffFacingFailure,
    PlacedTiltedFailure,
    CollisionFailure,
    GraspFailure,
    IKFailedFailure,
    JointLimitOnLiftFailure,
    HaltedHoldingFailure,
    NotHomeFailure,
)


class MissingContextError(ExecutionError):
    """A stage needs something an earlier stage should have provided (e.g. a grasp controller)."""

    def __init__(self, stage: str, what: str, hint: str) -> None:
        super().__init__(f"stage {stage!r} needs {what}: {hint}")
        self.stage, self.what = stage, what


class NotExecutableError(ExecutionError):
    """A pipeline stage names a skill that does not play the stage role (runner.api.StageSkill)."""

    def __init__(self, skill: str, executable: list[str]) -> None:
        super().__init__(
            f"skill {skill!r} cannot be executed as a stage (not a stage skill); stage skills: "
            f"{', '.join(sorted(executable))}"
        )
        self.skill = skill
        self.executable = sorted(executable)


class UnknownRequestError(ExecutionError):
    """A stage names a planned request the chosen plan does not contain; lists the valid ones."""

    def __init__(self, name: str, valid: list[str]) -> None:
        super().__init__(f"no planned request {name!r}; planned requests: {', '.join(valid)}")
        self.name = name
        self.valid = list(valid)


class PlanStartError(ExecutionError):
    """A planned request is played from a configuration it does not start at (a pipeline error)."""

    def __init__(self, request: str, gap: float) -> None:
        super().__init__(
            f"{request} starts {gap:.3f} rad away from the commanded configuration; "
            "reach it with a `reconnect` stage first"
        )
        self.request, self.gap = request, gap


class HomingError(ExecutionError):
    """The arm did not settle at home between jobs (the next job's R1 starts there)."""

    def __init__(self, gap: float, q_home) -> None:
        super().__init__(
            f"the arm stayed {gap:.3f} rad from its home set-point {list(map(float, q_home))}"
        )
        self.gap = gap
