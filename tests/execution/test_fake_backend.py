"""A job through the contract on a backend that is not the simulator (tests/execution/fake_backend.py).

Real planning (OMPL, TOPPRA, the collision world), the real skills and control loop; only the
backend is a kinematic fake. Shows what the executor asks of any backend: connect before the
first job, close after the last, stop after a failure, and a fault ends the job by name.
"""

from __future__ import annotations

import pytest

from runner.api.backend import Backend, SceneBackend
from runner.execution.job_outcome import FAILED, SUCCESS
from tests.execution.conftest import execute, variant
from tests.execution.fake_backend import FakeBackend


@pytest.fixture(scope="module")
def kinematic(standing):
    """P_B to the top left facing without servo and push: planned moves, approach, close, lift, R4, R5, release."""
    loaded, plan = standing
    return variant(loaded, "pb_left_top"), plan


def test_the_fake_is_a_backend_of_the_contract(kinematic):
    loaded, _ = kinematic
    fake = FakeBackend(loaded.cell)
    assert isinstance(fake, Backend) and isinstance(fake, SceneBackend)


def test_a_job_runs_on_the_fake_backend_connected_first_and_closed_last(
    kinematic, tmp_path, registry
):
    loaded, plan = kinematic
    fakes: list[FakeBackend] = []
    result = execute(
        loaded,
        plan,
        tmp_path,
        registry,
        backend_factory=lambda task: fakes.append(FakeBackend(task.cell)) or fakes[-1],
    )
    outcome = result.outcomes[0]
    assert outcome.status == SUCCESS, outcome.message
    assert [s["name"] for s in outcome.stages] == [s.name for s in loaded.pipeline.stages]
    fake = fakes[0]
    assert fake.calls == ["connect", "close"]
    assert [e.kind for e in fake.events()] == ["pick", "place"]
    assert fake.events()[-1].data["facing"] == "left_shelf/top/center"


def test_a_fault_ends_the_job_by_name_and_the_backend_is_stopped_then_closed(
    kinematic, tmp_path, registry
):
    loaded, plan = kinematic
    fakes: list[FakeBackend] = []
    result = execute(
        loaded,
        plan,
        tmp_path,
        registry,
        backend_factory=lambda task: (
            fakes.append(FakeBackend(task.cell, fault_at=1.0)) or fakes[-1]
        ),
    )
    outcome = result.outcomes[0]
    assert (outcome.status, outcome.failure) == (FAILED, "backend_fault")
    assert "protective_stop" in outcome.message and outcome.time == pytest.approx(1.0)
    assert (
        fakes[0].calls[0] == "connect"
        and fakes[0].calls[-1] == "close"
        and "stop" in fakes[0].calls
    )
