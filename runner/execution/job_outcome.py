"""The outcome of one job: success or a named failure, stage timings and metrics."""

from __future__ import annotations

from dataclasses import dataclass, field

from runner.execution.placement_record import Inspection, truth_summary

SUCCESS = "success"
FAILED = "failed"
INTERRUPTED = "interrupted"


@dataclass
class JobOutcome:
    """status: success | failed | interrupted; failure: a JobFailure kind (or 'execution_error')."""

    job: str
    product: str
    grasp: str | None
    status: str
    failure: str | None = None
    message: str = ""
    time: float | None = None  # backend time of the failure [s]
    sim_time: float = 0.0  # backend time the job took [s]
    wall_time: float = 0.0  # [s]
    stages: list[dict] = field(default_factory=list)
    metrics: dict = field(default_factory=dict)
    details: dict = field(
        default_factory=dict
    )  # the failure's data (drop cause, placement, colliding pairs)
    inspections: list[Inspection] = field(default_factory=list)  # placement verdicts, truth beside

    @property
    def verdict_matches_truth(self) -> bool | None:
        """Every placement verdict of the job is the ground truth's (None: nothing to compare)."""
        return truth_summary(self.inspections)

    @property
    def success(self) -> bool:
        """The job succeeded."""
        return self.status == SUCCESS

    def line(self) -> str:
        """One summary line for a person."""
        head = f"{self.job} ({self.product}, grasp {self.grasp or '-'}): "
        if self.success:
            return (
                head + f"success in {self.sim_time:.1f} s simulated ({self.wall_time:.1f} s wall)"
            )
        at = f" at t = {self.time:.2f} s" if self.time is not None else ""
        kind = f" {self.failure}" if self.failure else ""
        return head + f"{self.status.upper()}{kind}{at}: {self.message}"

    def to_dict(self) -> dict:
        """JSON-ready."""
        return {
            "job": self.job,
            "product": self.product,
            "grasp": self.grasp,
            "status": self.status,
            "failure": self.failure,
            "message": self.message,
            "time": self.time,
            "sim_time": self.sim_time,
            "wall_time": self.wall_time,
            "stages": self.stages,
            "metrics": self.metrics,
            "details": self.details,
            "inspections": [i.to_dict() for i in self.inspections],
            "verdict_matches_truth": self.verdict_matches_truth,
        }
