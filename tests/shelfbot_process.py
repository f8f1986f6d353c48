"""`shelfbot` as a real child process (this checkout's code), and strict readers of what it writes."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
TWO_JOBS = (
    REPO / "tests" / "tasks" / "two_jobs.yaml"
)  # P_B plans in ~0.5 s, the cracker box in ~2 s
TIMEOUT = 180  # [s] a guard against a hang, never a speed assertion


def shelfbot(args: list[str], prefix: tuple[str, ...] = (), **popen) -> subprocess.Popen:
    """Start `python -m runner ARGS` on this checkout, stdout and stderr piped as text."""
    env = dict(os.environ, PYTHONPATH=str(REPO), PYTHONUNBUFFERED="1")
    return subprocess.Popen(
        [*prefix, sys.executable, "-m", "runner", *args],
        cwd=REPO,
        env=env,
        text=True,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        **popen,
    )


def signal_after(
    process: subprocess.Popen, marker: str, signum: int, group: bool = False
) -> tuple[int, str, str]:
    """Send signum once a stderr line holds marker (to the process group: a terminal's Ctrl-C).

    Returns (exit code, stdout, stderr); fails when the process ends before the marker.
    """
    seen = []
    for line in process.stderr:
        seen.append(line)
        if marker in line:
            os.killpg(process.pid, signum) if group else process.send_signal(signum)
            break
    else:
        raise AssertionError(f"no {marker!r} on stderr:\n{''.join(seen)}")
    out, err = process.communicate(timeout=TIMEOUT)
    return process.returncode, out, "".join(seen) + err


def strict_load(path: Path) -> dict:
    """Parse JSON as the strictest readers do: NaN, Infinity and -Infinity are errors."""

    def refuse(constant: str) -> None:
        raise ValueError(f"{path}: {constant} is not JSON")

    return json.loads(path.read_text(encoding="utf-8"), parse_constant=refuse)


def rerun_verify(recording: Path) -> subprocess.CompletedProcess:
    """`rerun rrd verify FILE` with the rerun CLI installed beside this Python."""
    rerun = shutil.which("rerun", path=str(Path(sys.executable).parent)) or shutil.which("rerun")
    return subprocess.run(
        [rerun, "rrd", "verify", str(recording)], capture_output=True, text=True, timeout=TIMEOUT
    )


def the_run_folder(out: Path) -> Path:
    """The one `<timestamp>/` folder a command made below out."""
    folders = [p for p in out.iterdir() if p.is_dir()]
    assert len(folders) == 1, folders
    return folders[0]


def process_with_argument(text: str) -> list[int]:
    """Pids of live processes whose command line holds text (a run's workers share its argv)."""
    found = []
    for proc in Path("/proc").iterdir():
        try:
            if proc.name.isdigit() and text in (proc / "cmdline").read_bytes().decode(
                errors="replace"
            ):
                found.append(int(proc.name))
        except OSError:  # the process ended while being looked at
            continue
    return found
