"""The replay backend re-runs control against a recorded bag in lock-step: it reads what the
recorded run had received, compares each command with the recorded one, refuses what a cell
would, and names the stale streams once the bag has ended."""

from __future__ import annotations

import numpy as np
import pytest

from runner.api.exceptions import BackendConnectionError
from runner.backends.ros2.bag_timeline import BagTimeline
from runner.backends.ros2.exceptions import LimitError, StaleFrameError
from runner.backends.ros2.plugin import REPLAY_BAG, replay_backend, ros2_backend

pytestmark = pytest.mark.filterwarnings("ignore::pytest.PytestUnhandledThreadExceptionWarning")
STEPS = 150
NUDGE = np.array([0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.01])  # [rad] on the last joint


def set_points(q0: np.ndarray) -> list[np.ndarray]:
    """A slow move of the last joint and back [rad], one set-point per 2 ms tick."""
    s = np.sin(np.linspace(0, np.pi, STEPS))
    return [q0 + si * NUDGE for si in s]


@pytest.fixture
def bag(cell, served, tmp_path):
    """The bag of a recorded session: the move, a grasp force from tick 100, one frame."""
    b = ros2_backend(cell)
    b.record_into(tmp_path)
    b.connect()
    for k, q in enumerate(set_points(b.joint_state().position)):
        b.command_joint_positions(q)
        b.advance(0.002)
        if k == 100:
            b.command_grasp_force(1.5)
    b.rgbd()
    b.close()
    return tmp_path / "traffic"


@pytest.fixture
def replay(cell, bag, monkeypatch):
    monkeypatch.setenv(REPLAY_BAG, str(bag))
    backend = replay_backend(cell)
    backend.connect()
    return backend


def _replay_session(replay, q0: np.ndarray, offset: float = 0.0) -> None:
    for k, q in enumerate(set_points(q0)):
        replay.command_joint_positions(q + offset)
        replay.advance(0.002)
        if k == 100:
            replay.command_grasp_force(1.5)


def test_the_same_commands_replay_with_no_deviation(replay):
    q0 = replay.joint_state().position.copy()
    _replay_session(replay, q0)
    frame = replay.rgbd()
    assert frame.rgb.shape[2] == 3 and frame.depth.shape == frame.rgb.shape[:2]
    report = replay.link_report()
    arm = report["commands"]["forward_position_controller/commands"]
    assert arm["compared"] == STEPS and arm["max_deviation"] < 1e-12
    assert report["commands"]["wsg_50/gripper_command"]["max_deviation"] == 0.0
    assert replay.fault() is None


def test_the_replay_reads_what_the_recorded_run_received(replay, bag):
    timeline = BagTimeline(bag)
    states = [timeline.message(i) for i in timeline.index["/joint_states"]]
    q0 = replay.joint_state().position.copy()
    seen = []
    for q in set_points(q0):
        replay.command_joint_positions(q)
        replay.advance(0.002)
        seen.append(replay.joint_state().position[6])
    recorded = {float(m.position[6]) for m in states}
    assert set(seen) <= recorded  # every replayed reading is one the recorded run took
    assert max(seen) - q0[6] > 0.5 * NUDGE[6]  # and they follow the recorded move


def test_a_changed_controller_shows_as_a_deviation(replay):
    _replay_session(replay, replay.joint_state().position.copy(), offset=1e-3)
    arm = replay.link_report()["commands"]["forward_position_controller/commands"]
    assert arm["max_deviation"] == pytest.approx(1e-3, abs=1e-9)
    assert arm["first_command_deviating"] == 1


def test_a_command_outside_the_limits_is_refused(replay):
    q = replay.joint_state().position.copy()
    q[3] = 10.0
    with pytest.raises(LimitError, match="arm set-point"):
        replay.command_joint_positions(q)
    with pytest.raises(LimitError, match="grasp force"):
        replay.command_grasp_force(1e6)


def test_past_the_end_of_the_bag_the_streams_are_named_stale(replay):
    q0 = replay.joint_state().position.copy()
    _replay_session(replay, q0)
    replay.rgbd()
    for _ in range(200):
        replay.command_joint_positions(q0)
        replay.advance(0.002)
    fault = replay.fault()
    assert fault is not None and fault.kind == "stale_joint_states"
    assert replay.link_report()["bag_ended"]
    with pytest.raises(StaleFrameError):
        replay.rgbd()


def test_without_a_bag_connect_says_how_to_name_one(cell, monkeypatch):
    monkeypatch.delenv(REPLAY_BAG, raising=False)
    with pytest.raises(BackendConnectionError, match=REPLAY_BAG):
        replay_backend(cell).connect()
