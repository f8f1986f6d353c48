"""Watching a run while it records: a spawned native viewer, or a local web viewer for headless
machines, and the command that opens a finished recording.

Both stream over rerun's gRPC protocol beside the `.rrd` file (runner.recording.Recording's
sinks). The web viewer listens on 127.0.0.1 only; the line it prints says how to reach it from
another machine (an SSH tunnel) — nothing is opened to the network.
"""

from __future__ import annotations

import os
import shutil
import socket
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from urllib.parse import quote

import rerun as rr
import rerun_cli

from runner.config.issue_report import display_path
from runner.exceptions import ShelfbotError

LOCAL = "127.0.0.1"
VIEWER_PORT = 9876  # rerun's gRPC port of a spawned native viewer
WEB_PORT = 9090  # [HTTP] of the served web viewer
WEB_GRPC_PORT = 9877  # its gRPC proxy
STARTUP = 15.0  # [s] a server gets to listen before the run goes on without it


class LiveViewError(ShelfbotError):
    """A live view that cannot start: which one and why."""

    def __init__(self, view: str, reason: str) -> None:
        super().__init__(f"{view}: {reason}")
        self.view, self.reason = view, reason


@dataclass(frozen=True)
class LiveView:
    """A viewer a recording streams to: its gRPC proxy URL, and a line for the person."""

    url: str
    hint: str
    server: int | None = None  # the pid of a server this run started (it outlives the run)

    def sinks(self) -> list[rr.GrpcSink]:
        """The recording's extra sinks."""
        return [rr.GrpcSink(self.url)]


def proxy_url(port: int) -> str:
    """rerun's gRPC proxy URL on this machine."""
    return f"rerun+http://{LOCAL}:{port}/proxy"


def viewer_binary() -> Path | None:
    """The `rerun` viewer beside this Python (the venv's), else on PATH; None when there is none."""
    found = shutil.which("rerun", path=str(Path(sys.executable).parent)) or shutil.which("rerun")
    return Path(found) if found else None


def open_command(recording: Path) -> str:
    """A shell command that opens `recording`, outside the venv too (the viewer's full path)."""
    binary = viewer_binary()
    viewer = display_path(binary) if binary else f"{display_path(Path(sys.executable))} -m rerun"
    return f"{viewer} {display_path(recording)}"


def has_display() -> bool:
    """An X11 or Wayland display to open a window on."""
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


def server_executable() -> Path | None:
    """The viewer's own executable (rerun_cli's), not the Python wrapper that runs it as a child:
    the pid a server prints is then the process to stop."""
    inner = Path(rerun_cli.__file__).parent / "rerun"
    return inner if inner.is_file() else viewer_binary()


def spawn_viewer(port: int = VIEWER_PORT) -> LiveView:
    """Start the native viewer listening on 127.0.0.1:port; LiveViewError without one or a display.

    A viewer already listening there (the person's own) gets the stream instead, as with rerun.
    """
    if not has_display():
        raise LiveViewError("--viewer", "no display to open it on; use --serve-web")
    pid = _start("--viewer", ["--port", str(port)])
    return LiveView(proxy_url(port), f"streaming to the rerun viewer at {proxy_url(port)}", pid)


def serve_web(web_port: int = WEB_PORT, grpc_port: int = WEB_GRPC_PORT) -> LiveView:
    """A web viewer on http://127.0.0.1:web_port fed by a gRPC proxy on grpc_port, both local
    (each port, when taken, replaced by a free one).

    The server is its own process and outlives the run, so the recording stays viewable; the
    hint gives its URL, the SSH tunnel that reaches it from elsewhere and how to stop it.
    """
    web_port, grpc_port = free_port(web_port), free_port(grpc_port)
    arguments = ["--serve-web", "--port", str(grpc_port), "--web-viewer-port", str(web_port)]
    pid = _start("--serve-web", arguments)
    url = proxy_url(grpc_port)
    return LiveView(url, _web_hint(web_port, grpc_port, url, pid), pid)


def _start(flag: str, arguments: list[str]) -> int:
    """Start the viewer executable bound to 127.0.0.1 with arguments (its own session, outliving
    the run); its pid once its gRPC port listens, else LiveViewError naming the flag."""
    executable = server_executable()
    if executable is None:
        raise LiveViewError(flag, "no rerun viewer installed (pip install rerun-sdk)")
    command = [str(executable), "--bind", LOCAL, *arguments]
    server = subprocess.Popen(
        command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True
    )
    port = int(arguments[arguments.index("--port") + 1])
    if not _listening(port, server):
        server.kill()
        raise LiveViewError(flag, f"the rerun viewer did not listen on {LOCAL}:{port}")
    return server.pid


def _web_hint(web_port: int, grpc_port: int, url: str, pid: int) -> str:
    tunnel = f"ssh -L {web_port}:{LOCAL}:{web_port} -L {grpc_port}:{LOCAL}:{grpc_port} HOST"
    return (
        f"web viewer: open http://{LOCAL}:{web_port}/?url={quote(url, safe='')} (local only; from another "
        f"machine: `{tunnel}`, then the same URL); stop the server with `kill {pid}`"
    )


def free_port(preferred: int) -> int:
    """preferred when nothing on 127.0.0.1 holds it, else a port the system finds free."""
    with socket.socket() as probe:
        try:
            probe.bind((LOCAL, preferred))
        except OSError:
            probe.bind((LOCAL, 0))
        return probe.getsockname()[1]


def _listening(port: int, server: subprocess.Popen) -> bool:
    """Wait until something accepts connections on LOCAL:port, or the server exited."""
    deadline = time.monotonic() + STARTUP
    while time.monotonic() < deadline and server.poll() is None:
        with socket.socket() as probe:
            probe.settimeout(0.2)
            if probe.connect_ex((LOCAL, port)) == 0:
                return True
        time.sleep(0.1)
    return False


def start_live(viewer: bool, web: bool) -> tuple[LiveView | None, str | None]:
    """The live view the flags ask for (--serve-web before --viewer), and a line for the person:
    the URL, or why there is none (the run then records to its file alone)."""
    try:
        view = serve_web() if web else spawn_viewer() if viewer else None
    except LiveViewError as error:
        return None, f"{error}; recording to the file only"
    return view, view.hint if view else None
