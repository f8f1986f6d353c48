"""End to end over loopback DDS, each test on a DDS domain of its own: `shelfbot ros2 sim-driver`
serving the simulator and `shelfbot run --backend ros2` against it, as two processes.

The refill task succeeds on every job with a report naming the ros2 backend and a bag rosbags
reads back, and the replay backend re-runs it from that bag to the same ends; a killed driver, a stale wrench stream and a SIGTERM each end in a named failure
with the gripper still closed on the held product.
"""

from __future__ import annotations

import signal
import subprocess
import sys
from pathlib import Path

import pytest
from rosbags.rosbag2 import Reader

from runner.backends.ros2.bag_recorder import typestore
from tests.backends.ros2.conftest import unique_domain
from tests.shelfbot_process import REPO, TIMEOUT, TWO_JOBS, shelfbot, strict_load

pytestmark = pytest.mark.slow
REFILL = REPO / "tasks" / "refill.yaml"
CELL = REPO / "cells" / "action_cube.yaml"
RUN_TIMEOUT = 1500  # [s] a hang guard for the whole refill at (under load) half real time
MEAN_DEVIATION = 0.002  # [rad] replayed arm set-points from the recorded ones, on average


@pytest.fixture
def domain(monkeypatch) -> int:
    """ROS_DOMAIN_ID for both processes of one test."""
    domain_id = unique_domain()
    monkeypatch.setenv("ROS_DOMAIN_ID", str(domain_id))
    return domain_id


def start_driver(task: Path, *extra: str) -> subprocess.Popen:
    """The sim-driver of `task`'s products, once it says it serves."""
    driver = shelfbot(["ros2", "sim-driver", str(CELL), "--task", str(task), *extra])
    line = driver.stderr.readline()
    assert "serving" in line, line + driver.stderr.read()
    return driver


def stop_driver(driver: subprocess.Popen) -> str:
    """Ctrl-C the driver; its last words (what the fingers hold)."""
    if driver.poll() is None:
        driver.send_signal(signal.SIGINT)
    return driver.communicate(timeout=TIMEOUT)[1]


def run(task: Path, out: Path) -> subprocess.Popen:
    return shelfbot(["run", str(task), "--backend", "ros2", "--out", str(out)])


def until(process: subprocess.Popen, marker: str) -> list[str]:
    """stderr lines of `process` up to the first holding `marker`."""
    seen = []
    for line in process.stderr:
        seen.append(line)
        if marker in line:
            return seen
    raise AssertionError(f"no {marker!r} on stderr:\n{''.join(seen)}")


def report_of(out: Path) -> dict:
    (folder,) = [p for p in out.iterdir() if p.is_dir()]
    return strict_load(folder / "report.json")


def bag_messages(out: Path, topic: str) -> list[tuple[int, object]]:
    """(time [ns], message) of `topic` in the run's bag, oldest first."""
    (folder,) = [p for p in out.iterdir() if p.is_dir()]
    store = typestore()
    with Reader(folder / "traffic") as bag:
        found = [c for c in bag.connections if c.topic == topic]
        return [(t, store.deserialize_cdr(raw, c.msgtype)) for c, t, raw in bag.messages(found)]


def never_opened(out: Path) -> None:
    """The last gripper command squeezes, and no opening speed was sent once a force was."""
    forces = bag_messages(out, "/wsg_50/gripper_command")
    assert forces and forces[-1][1].max_effort > 0
    first_force = forces[0][0]
    opening = [t for t, m in bag_messages(out, "/wsg_50/goal_speed") if m.data > 0]
    assert not [t for t in opening if t > first_force]


def test_refill_succeeds_on_the_ros2_backend_and_replays_from_its_bag(
    domain, tmp_path, monkeypatch
):
    driver = start_driver(REFILL)
    try:
        client = run(REFILL, tmp_path)
        out, err = client.communicate(timeout=RUN_TIMEOUT)
    finally:
        stop_driver(driver)
    assert client.returncode == 0, out + err
    report = report_of(tmp_path)
    assert report["backend"]["name"] == "ros2"
    assert [j["status"] for j in report["jobs"]] == ["success"] * 4
    link = report["backend"]["link"]
    assert link["fault"] is None and link["ticks"] > 0 and "late_ticks" in link
    states = bag_messages(tmp_path, "/joint_states")
    assert len(states) > 1000 and list(states[0][1].name)[0] == "iiwa_joint_1"
    replayed_from_the_bag(tmp_path, report, monkeypatch)


def replayed_from_the_bag(out: Path, recorded: dict, monkeypatch) -> None:
    """`run --backend replay` on the run's bag ends every job as the recorded run did, its arm
    set-points in lock-step with the recorded ones."""
    (folder,) = [p for p in out.iterdir() if p.is_dir()]
    monkeypatch.setenv("SHELFBOT_REPLAY_BAG", str(folder / "traffic"))
    replay = shelfbot(["run", str(REFILL), "--backend", "replay", "--out", str(out / "replay")])
    stdout, stderr = replay.communicate(timeout=RUN_TIMEOUT)
    assert replay.returncode == 0, stdout + stderr
    report = report_of(out / "replay")
    assert report["backend"]["name"] == "replay"
    assert [j["status"] for j in report["jobs"]] == [j["status"] for j in recorded["jobs"]]
    link = report["backend"]["link"]
    arm = link["commands"]["forward_position_controller/commands"]
    assert arm["compared"] >= 0.99 * link["recorded_steps"]
    assert arm["mean_deviation"] < MEAN_DEVIATION


def _held_failure(report: dict) -> dict:
    job = report["jobs"][0]
    assert job["job"] == "pb_left_top" and job["status"] == "failed"
    return job


def test_a_killed_driver_is_a_named_failure_and_the_fingers_are_not_opened(domain, tmp_path):
    driver = start_driver(TWO_JOBS)
    client = run(TWO_JOBS, tmp_path)
    until(client, "pb_left_top: lift")
    driver.kill()
    driver.communicate(timeout=TIMEOUT)
    out, err = client.communicate(timeout=TIMEOUT)
    assert client.returncode == 1, out + err
    job = _held_failure(report_of(tmp_path))
    assert job["failure"] == "backend_fault" and "stale_" in job["message"]
    assert job["details"]["recovery"] == "held_and_stopped"
    never_opened(tmp_path)


def test_a_stale_wrench_stream_stops_the_job_holding_the_product(domain, tmp_path):
    driver = start_driver(TWO_JOBS, "--mute", "tactile/left/wrench=0.5")
    try:
        client = run(TWO_JOBS, tmp_path)
        out, err = client.communicate(timeout=TIMEOUT * 3)
    finally:
        last_words = stop_driver(driver)
    assert client.returncode == 1, out + err
    job = _held_failure(report_of(tmp_path))
    assert job["failure"] == "backend_fault"
    assert "stale_tactile_left_wrench" in job["message"]
    assert "holding pb_left_top" in last_words, last_words
    never_opened(tmp_path)


def test_a_sigterm_halts_the_arm_and_keeps_the_product_squeezed(domain, tmp_path):
    driver = start_driver(TWO_JOBS)
    try:
        client = run(TWO_JOBS, tmp_path)
        until(client, "pb_left_top: lift")
        client.send_signal(signal.SIGTERM)
        out, err = client.communicate(timeout=TIMEOUT)
    finally:
        last_words = stop_driver(driver)
    assert client.returncode == 143, out + err
    report = report_of(tmp_path)
    assert report["interrupted"] and report["signal"] == "SIGTERM"
    assert "holding pb_left_top" in last_words, last_words
    force = float(last_words.split("holding pb_left_top with ")[1].split(" N")[0])
    assert force > 0.5
    never_opened(tmp_path)


def test_the_cli_refuses_a_malformed_mute(domain):
    done = subprocess.run(
        [sys.executable, "-m", "runner", "ros2", "sim-driver", str(CELL), "--mute", "x"],
        cwd=REPO,
        capture_output=True,
        text=True,
        env={"PYTHONPATH": str(REPO), "PATH": "/usr/bin:/bin"},
    )
    assert done.returncode == 2 and "TOPIC=SECONDS" in done.stderr
    assert "Traceback" not in done.stderr
