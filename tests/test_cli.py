"""The command line: thin commands, honest exit codes."""

from __future__ import annotations

import json
import os
import select
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from typer.testing import CliRunner

from runner.cli import EXIT_INTERRUPTED, EXIT_INVALID, EXIT_OK, app

REPO = Path(__file__).resolve().parents[1]
runner = CliRunner()


def test_skills_lists_every_builtin_with_its_parameters():
    result = runner.invoke(app, ["skills"])
    assert result.exit_code == 0
    assert "visual_servo" in result.output
    assert (
        "    tolerance (number; default 0.001): Stop under this 3D feature error" in result.output
    )
    assert "request (text; required): Which planned request to execute" in result.output
    assert "k_d (number; optional): Dynamic gain k_d" in result.output
    assert "speeds (list of numbers; default [0.01, 0.02, 0.035, 0.05])" in result.output
    assert "Optional" not in result.output and "|" not in result.output


def test_objects_show_prints_the_product_as_loaded():
    result = runner.invoke(app, ["objects", "show", "P_A", "--library", str(REPO / "objects")])
    assert result.exit_code == 0
    shown = json.loads(result.output.split("\n", 1)[1])
    assert shown["mu"] == 0.68 and shown["grasps"][0]["name"] == "top"


def test_objects_show_unknown_product_lists_the_valid_ones():
    result = runner.invoke(app, ["objects", "show", "P_Z", "--library", str(REPO / "objects")])
    assert result.exit_code == EXIT_INVALID
    assert "unknown product 'P_Z'; products: P_A, P_B" in result.output


def test_validate_a_missing_path_is_a_user_error_not_a_crash():
    result = runner.invoke(app, ["validate", "no/such/file.yaml"])
    assert result.exit_code == EXIT_INVALID and "no such file or folder" in result.output


def test_validate_unknown_format_is_refused():
    result = runner.invoke(app, ["validate", "--format", "xml", str(REPO / "tasks")])
    assert result.exit_code == EXIT_INVALID and "one of: text, json, github" in result.output


def test_run_on_a_broken_task_exits_2_with_located_errors():
    bad = REPO / "tests" / "config" / "project" / "bad" / "bad_refs.yaml"
    result = runner.invoke(app, ["run", str(bad)])
    assert result.exit_code == EXIT_INVALID
    assert "bad_refs.yaml:12:14: jobs[0].product: unknown product 'cereal'" in result.output


def _project_copy(tmp_path: Path) -> Path:
    import shutil

    for folder in ("objects", "cells"):
        shutil.copytree(REPO / folder, tmp_path / folder)
    return tmp_path


def test_objects_capture_renders_every_pregrasp_view_of_a_product(tmp_path, monkeypatch):
    project = _project_copy(tmp_path)
    images = project / "objects" / "images" / "tea_box"
    for stale in images.iterdir():
        stale.unlink()
    monkeypatch.chdir(project)
    result = runner.invoke(app, ["objects", "capture", "tea_box"])
    assert result.exit_code == 0, result.output
    assert {p.name for p in images.iterdir()} == {
        "top.png",
        "top.depth.png",
        "front.png",
        "front.depth.png",
    }
    assert result.output.splitlines()[0] == (
        "tea_box/top: wrote objects/images/tea_box/top.png and objects/images/tea_box/top.depth.png"
    )
    assert runner.invoke(app, ["validate", "objects/tea_box.yaml"]).exit_code == 0
    first = {p.name: p.read_bytes() for p in images.iterdir()}
    again = runner.invoke(app, ["objects", "capture", "tea_box"])
    assert again.exit_code == 0, again.output
    assert {p.name: p.read_bytes() for p in images.iterdir()} == first
    assert again.output.splitlines()[1] == (
        "tea_box/front: objects/images/tea_box/front.png and "
        "objects/images/tea_box/front.depth.png unchanged"
    )


def test_objects_capture_of_an_unchanged_product_leaves_the_shipped_files_alone(
    tmp_path, monkeypatch
):
    """The shipped views were rendered before the float32 z-buffer; a count or two differ by one."""
    project = _project_copy(tmp_path)
    images = project / "objects" / "images" / "P_A"
    before = {p.name: (p.read_bytes(), p.stat().st_mtime_ns) for p in images.iterdir()}
    monkeypatch.chdir(project)
    result = runner.invoke(app, ["objects", "capture", "P_A"])
    assert result.exit_code == 0, result.output
    assert {p.name: (p.read_bytes(), p.stat().st_mtime_ns) for p in images.iterdir()} == before
    assert result.output.splitlines() == [
        f"P_A/{g}: objects/images/P_A/{g}.png and objects/images/P_A/{g}.depth.png unchanged"
        for g in ("top", "front")
    ]


@pytest.mark.parametrize("command", ["run", "plan"])
@pytest.mark.parametrize("workers", ["0", "-2"])
def test_fewer_than_one_worker_is_a_usage_error(command, workers):
    result = runner.invoke(
        app, [command, str(REPO / "tasks" / "refill.yaml"), "--workers", workers]
    )
    assert result.exit_code == EXIT_INVALID
    assert f"Invalid value for '--workers': must be >= 1, got {workers}" in result.output
    assert "planning" not in result.output


def shelfbot(args: list[str], cwd: Path, **kwargs) -> subprocess.Popen:
    """`python -m runner *args` as a real process in `cwd`, importing this checkout's code."""
    path = os.pathsep.join([str(REPO), os.environ.get("PYTHONPATH", "")])
    env = {**os.environ, "PYTHONPATH": path}
    return subprocess.Popen([sys.executable, "-m", "runner", *args], cwd=cwd, env=env, **kwargs)


def at_a_terminal(args: list[str], cwd: Path, prompt: bytes, answer) -> tuple[int, str]:
    """Run shelfbot on a pseudo-terminal; at `prompt`, answer(process, terminal fd). Exit code, screen."""
    master, slave = os.openpty()
    process = shelfbot(args, cwd, stdin=slave, stdout=slave, stderr=slave, start_new_session=True)
    os.close(slave)
    screen, answered, deadline = b"", False, time.monotonic() + 120
    while time.monotonic() < deadline:
        if not select.select([master], [], [], 1.0)[0]:
            continue
        try:
            chunk = os.read(master, 4096)
        except OSError:  # EIO: the process closed the terminal
            break
        screen += chunk
        if not answered and prompt in screen:
            answer(process, master)
            answered = True
    os.close(master)
    return process.wait(timeout=30), screen.decode().replace("\r\n", "\n")


def test_calibrate_without_a_terminal_refuses_and_writes_nothing(tmp_path):
    project = _project_copy(tmp_path)
    before = (project / "objects" / "P_B.yaml").read_bytes()
    process = shelfbot(
        ["calibrate", "P_B"],
        project,
        stdin=subprocess.DEVNULL,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    out, err = process.communicate(timeout=120)
    assert process.returncode == EXIT_INVALID
    assert out == ""
    assert err == "error: refusing to write objects/P_B.yaml without a terminal; pass --yes\n"
    assert (project / "objects" / "P_B.yaml").read_bytes() == before


def test_calibrate_at_a_terminal_asks_and_writes_only_when_told(tmp_path, monkeypatch):
    project = _project_copy(tmp_path)
    before = (project / "objects" / "P_B.yaml").read_text()
    code, screen = at_a_terminal(
        ["calibrate", "P_B"],
        project,
        b"write objects/P_B.yaml? [y/N]",
        lambda process, terminal: os.write(terminal, b"n\n"),
    )
    assert code == EXIT_OK and "-mu: 0.82" in screen and screen.rstrip().endswith("not written")
    assert (project / "objects" / "P_B.yaml").read_text() == before
    monkeypatch.chdir(project)
    accepted = runner.invoke(app, ["calibrate", "P_B", "--yes"])
    assert accepted.exit_code == 0, accepted.output
    after = (project / "objects" / "P_B.yaml").read_text()
    assert "mu: 0.82 " not in after and "# what the controller believes" in after


def test_calibrate_interrupted_at_the_question_writes_nothing(tmp_path):
    project = _project_copy(tmp_path)
    before = (project / "objects" / "P_B.yaml").read_bytes()
    code, screen = at_a_terminal(
        ["calibrate", "P_B"],
        project,
        b"write objects/P_B.yaml? [y/N]",
        lambda process, terminal: process.send_signal(signal.SIGINT),
    )
    assert code == EXIT_INTERRUPTED, screen  # once seen 1 in a loaded suite run: the screen says
    assert screen.rstrip().endswith("interrupted: not written"), screen
    assert "Traceback" not in screen and "Aborted" not in screen
    assert (project / "objects" / "P_B.yaml").read_bytes() == before


def test_backends_lists_the_builtin_simulator_with_its_origin():
    result = runner.invoke(app, ["backends"])
    assert result.exit_code == EXIT_OK
    assert "sim  (built-in runner.backends.sim.plugin:sim_backend)" in result.output
    assert "The embedded simulator" in result.output


def test_run_on_an_unknown_backend_exits_2_listing_the_registered_ones(tmp_path):
    result = runner.invoke(
        app,
        [
            "run",
            str(REPO / "tasks" / "refill.yaml"),
            "--backend",
            "hardware",
            "--out",
            str(tmp_path),
        ],
    )
    assert result.exit_code == EXIT_INVALID
    assert "unknown backend 'hardware'; registered backends: replay, ros2, sim" in result.output
    assert list(tmp_path.iterdir()) == []  # refused before any run folder


def test_a_file_of_the_wrong_kind_is_named_with_its_article():
    result = runner.invoke(app, ["objects", "list", "--library", str(REPO / "tasks")])
    assert result.exit_code == EXIT_INVALID
    assert "kind: expected an object file, got a task file" in result.output


def test_version_is_the_package_metadata():
    from importlib.metadata import version

    result = runner.invoke(app, ["--version"])
    assert result.exit_code == EXIT_OK and result.output == f"shelfbot {version('shelfbot')}\n"


def _help_pages(command, path=()):
    """Every command's path below `command` (a click group or command)."""
    yield path
    for name, sub in getattr(command, "commands", {}).items():
        yield from _help_pages(sub, (*path, name))


def test_every_help_page_names_values_readably():
    import re

    import typer.main

    pages = list(_help_pages(typer.main.get_command(app)))
    assert ("objects", "capture") in pages and ("run",) in pages
    for page in pages:
        result = runner.invoke(app, [*page, "--help"], prog_name="shelfbot", terminal_width=200)
        assert result.exit_code == 0, page
        assert not re.search(r"<(bool|str|int|float|path|list)", result.output), page
        usage = next(line for line in result.output.splitlines() if "Usage:" in line)
        assert "{" not in usage and "}" not in usage, usage
    run_usage = runner.invoke(app, ["run", "--help"], prog_name="shelfbot").output
    assert "Usage: shelfbot run [OPTIONS] TASK" in run_usage
    assert re.search(r"--out +PATH", run_usage) and re.search(r"--workers +INTEGER", run_usage)


def _python(args: list[str], **env_vars: str) -> subprocess.CompletedProcess:
    """This checkout's Python with `args`, in the repository, output captured."""
    env = {**os.environ, "PYTHONPATH": str(REPO), **env_vars}
    return subprocess.run(
        [sys.executable, *args], cwd=REPO, env=env, capture_output=True, text=True, timeout=120
    )


def test_shell_completion_is_offered():
    # typer's own switch for tests: the shell named, not detected from the parent processes
    # (a test run without a shell among its ancestors detects none)
    result = _python(
        ["-m", "runner", "--show-completion", "bash"],
        _TYPER_COMPLETE_TEST_DISABLE_SHELL_DETECTION="1",
    )
    assert result.returncode == 0, result.stderr
    assert "_SHELFBOT_COMPLETE=complete_bash" in result.stdout
    listed = runner.invoke(app, ["--help"]).output
    assert "--install-completion" in listed and "--show-completion" in listed


def test_help_loads_no_engine():
    """`shelfbot --help` and typos stay quick: the commands import the engine only when they run."""
    probe = (
        "import sys, runner.cli; "
        "print(sorted(m for m in ('pinocchio', 'numpy', 'runner.config.loader', 'runner.api', "
        "'ompl', 'rerun', 'mujoco') if m in sys.modules))"
    )
    result = _python(["-c", probe])
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "[]"


def test_a_bad_option_value_is_said_in_the_projects_words():
    task = str(REPO / "tasks" / "refill.yaml")
    result = runner.invoke(app, ["plan", task, "--workers", "x"], terminal_width=200)
    assert result.exit_code == EXIT_INVALID
    assert "Invalid value for '--workers': expected an integer, got 'x'" in result.output
    assert "Input should be" not in result.output
