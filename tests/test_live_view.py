"""Live views: the local web viewer's server (a real `rerun --serve-web` process, ended by its
pid), the native viewer's refusal without a display, and the hint that opens a recording."""

from __future__ import annotations

import os
import re
import shlex
import signal
import subprocess
from pathlib import Path

import pytest
import rerun as rr
from typer.testing import CliRunner

from runner.cli import app
from runner.live_view import LOCAL, free_port, open_command, serve_web, start_live


def _listeners(port: int) -> set[str]:
    """The local addresses (hex, /proc/net/tcp) listening on port: 0100007F is 127.0.0.1."""
    found = set()
    for line in Path("/proc/net/tcp").read_text().splitlines()[1:]:
        local, state = line.split()[1], line.split()[3]
        address, hex_port = local.split(":")
        if int(hex_port, 16) == port and state == "0A":  # LISTEN
            found.add(address)
    return found


@pytest.fixture
def web_view():
    view = serve_web(free_port(0), free_port(0))
    yield view
    os.kill(view.server, signal.SIGTERM)  # the server this test started, by its pid


@pytest.mark.skipif(not Path("/proc/net/tcp").exists(), reason="reads Linux's socket table")
def test_serve_web_listens_on_localhost_only_and_takes_a_stream(web_view):
    port = int(web_view.url.rsplit(":", 1)[1].split("/")[0])
    assert _listeners(port) == {"0100007F"}  # 127.0.0.1 and nothing else
    assert f"http://{LOCAL}:" in web_view.hint and "ssh -L" in web_view.hint
    assert f"kill {web_view.server}" in web_view.hint
    stream = rr.RecordingStream("shelfbot_test")
    stream.set_sinks(*web_view.sinks())
    stream.log("world/point", rr.Points3D([[0, 0, 0]]))
    stream.flush()
    stream.disconnect()
    assert _listeners(port) == {"0100007F"}  # still serving after the stream ended


def test_viewer_without_a_display_says_why_and_the_run_records_to_its_file(monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    view, line = start_live(viewer=True, web=False)
    assert view is None
    assert "no display" in line and "--serve-web" in line and "file only" in line


def test_no_flag_no_live_view():
    assert start_live(viewer=False, web=False) == (None, None)


def test_the_printed_command_opens_the_viewer_outside_the_venv():
    command = shlex.split(open_command(Path("runs/x/run.rrd")))
    assert command[-1] == str(Path("runs/x/run.rrd"))
    done = subprocess.run(
        [*command[:-1], "--version"],
        env={"PATH": "/usr/bin:/bin", "HOME": os.environ.get("HOME", "/tmp")},
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert done.returncode == 0 and "rerun" in done.stdout


def test_plan_serve_web_streams_the_dry_run_and_leaves_the_server_for_the_person(tmp_path):
    """`plan --serve-web` (the same option as `run --dry-run --serve-web`): the URL is printed
    before planning starts, the plan is streamed, and the server outlives the command."""
    task = Path(__file__).resolve().parent / "campaign" / "one_job.yaml"
    result = CliRunner().invoke(app, ["plan", str(task), "--out", str(tmp_path), "--serve-web"])
    found = re.search(r"kill (\d+)", result.output)
    assert found, result.output
    pid = int(found.group(1))
    try:
        assert result.exit_code == 0, result.output
        assert "web viewer: open http://127.0.0.1:" in result.output
        os.kill(pid, 0)  # still serving what was streamed
        assert list(tmp_path.glob("*/plan.rrd"))
    finally:
        os.kill(pid, signal.SIGTERM)  # the server this test started
