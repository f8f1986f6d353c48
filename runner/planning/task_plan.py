"""Results of the task/grasp planner: per request R_i, per grasp attempt, per job, per task (4.5)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from runner.planning.pose_spread import SpreadMargin
from runner.planning.segment import Segment
from runner.robot import Robot, T_world_object


@dataclass(frozen=True)
class RequestResult:
    """R_i: its segments q_i1..q_iN with modalities m_i1..m_iN (N in {1, 2}) and planning time [s];
    the motion and goal its pipeline stage declared (runner.config.plan_request)."""

    name: str
    segments: tuple[Segment, ...]
    branch: str
    planning_time: float
    motion: str = ""
    goal: str = ""

    @property
    def holding(self) -> bool:
        """The product is in the fingers along this request (a held, pivot-aware or
        vertical-object motion)."""
        return self.motion in ("held", "pivot_aware", "vertical_object")

    @property
    def modalities(self) -> tuple[int, ...]:
        """(m_i1, ..., m_iN)."""
        return tuple(s.modality for s in self.segments)

    def to_dict(self, samples: bool = True) -> dict:
        """JSON-ready."""
        return {
            "name": self.name,
            "motion": self.motion,
            "goal": self.goal,
            "branch": self.branch,
            "planning_time": self.planning_time,
            "modalities": list(self.modalities),
            "segments": [s.to_dict(samples) for s in self.segments],
        }


@dataclass(frozen=True)
class GraspAttempt:
    """The chain (4.5) for one grasp; on failure, which request failed and why."""

    grasp: str
    requests: tuple[RequestResult, ...]
    failed_request: str | None
    reason: str | None
    message: str
    planning_time: float
    T_object_grasp: np.ndarray = field(default_factory=lambda: np.eye(4))  # catalogued grasp (4x4)
    spread: SpreadMargin | None = None  # joint margin of approach and lift over the pose spread

    def holds(self, required: float) -> bool:
        """Feasible, its approach and lift keeping `required` joint margin [rad] over the spread."""
        return self.feasible and self.spread is not None and self.spread.margin >= required

    @property
    def feasible(self) -> bool:
        """Every request of the chain planned."""
        return self.failed_request is None

    @property
    def length(self) -> float:
        """Joint-space length of the whole chain [rad]."""
        return sum(s.length for r in self.requests for s in r.segments)

    @property
    def pivots(self) -> int:
        """Segments of the chain that pivot the object in the fingers (modality 1)."""
        return sum(m == 1 for r in self.requests for m in r.modalities)

    @property
    def duration(self) -> float:
        """Execution time of the whole chain [s]."""
        return sum(s.duration for r in self.requests for s in r.segments)

    def to_dict(self, samples: bool = True) -> dict:
        """JSON-ready."""
        return {
            "grasp": self.grasp,
            "T_object_grasp": self.T_object_grasp.tolist(),
            "feasible": self.feasible,
            "failed_request": self.failed_request,
            "reason": self.reason,
            "message": self.message,
            "planning_time": self.planning_time,
            "length": self.length,
            "duration": self.duration,
            "spread_margin": self.spread.to_dict() if self.spread is not None else None,
            "requests": [r.to_dict(samples) for r in self.requests],
        }


@dataclass(frozen=True)
class JobPlan:
    """One job: every grasp attempt and the chosen grasp (None when no grasp planned through)."""

    job: str
    product: str
    chosen_grasp: str | None
    attempts: tuple[GraspAttempt, ...]
    planning_time: float

    @property
    def feasible(self) -> bool:
        """A grasp was chosen."""
        return self.chosen_grasp is not None

    @property
    def chosen(self) -> GraspAttempt | None:
        """The chosen attempt."""
        return next((a for a in self.attempts if a.grasp == self.chosen_grasp), None)

    def to_dict(self, samples: bool = True) -> dict:
        """JSON-ready; samples only for the chosen attempt."""
        return {
            "job": self.job,
            "product": self.product,
            "chosen_grasp": self.chosen_grasp,
            "feasible": self.feasible,
            "planning_time": self.planning_time,
            "attempts": [
                a.to_dict(samples and a.grasp == self.chosen_grasp) for a in self.attempts
            ],
        }


@dataclass(frozen=True)
class TaskPlan:
    """Every job of a task, planned in order."""

    task: str
    jobs: tuple[JobPlan, ...]
    planning_time: float

    @property
    def feasible(self) -> bool:
        """Every job planned."""
        return all(j.feasible for j in self.jobs)

    def to_dict(self, samples: bool = True) -> dict:
        """JSON-ready."""
        return {
            "task": self.task,
            "feasible": self.feasible,
            "planning_time": self.planning_time,
            "jobs": [j.to_dict(samples) for j in self.jobs],
        }


def object_poses(robot: Robot, T_object_grasp: np.ndarray, segment: Segment) -> np.ndarray:
    """T_base_object (n, 4, 4) of the held object along a segment, through the virtual joint (4.2)."""
    T_grasp_object0 = np.linalg.inv(T_object_grasp)
    return np.array(
        [
            T_world_object(robot.T_world_grasp(q), theta, T_grasp_object0)
            for q, theta in zip(segment.q, segment.pivot)
        ]
    )
