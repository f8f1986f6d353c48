"""The output folder: checked before any planning (one line, exit 2, nothing created), `--out DIR`.

The read-only cases need permission bits to be enforced. The tests run as root, which ignores
them; there the command runs as root without CAP_DAC_OVERRIDE (`setpriv`), which obeys them.
"""

from __future__ import annotations

import os
import shutil
import stat
from pathlib import Path

import pytest
from typer.testing import CliRunner

from runner.cli import EXIT_INVALID, app
from runner.run_folder import new_run_dir, output_problem
from tests.shelfbot_process import REPO, TWO_JOBS, shelfbot

HINT = "; choose another with --out DIR"
BAD_CONFIG = REPO / "tests" / "config" / "project" / "bad" / "bad_refs.yaml"


def _tree(folder: Path) -> list[str]:
    return sorted(str(p.relative_to(folder)) for p in folder.rglob("*"))


def _refused(args: list[str], folder: Path) -> str:
    """Invoke shelfbot ARGS; it must exit 2 having created nothing below folder. Its stderr."""
    before = _tree(folder)
    result = CliRunner().invoke(app, args)
    assert result.exit_code == EXIT_INVALID, result.output
    assert _tree(folder) == before
    return result.stderr


@pytest.mark.parametrize("command", ["plan", "run"])
def test_a_file_named_like_the_output_folder_is_refused_before_planning(tmp_path, command):
    (tmp_path / "runs").write_text("not a folder")
    err = _refused([command, str(TWO_JOBS), "--out", str(tmp_path / "runs")], tmp_path)
    assert err == f"error: output folder {tmp_path / 'runs'}: it is a file, not a folder{HINT}\n"


def test_an_output_folder_under_a_regular_file_is_refused(tmp_path):
    (tmp_path / "notes.txt").write_text("a file")
    out = tmp_path / "notes.txt" / "runs"
    err = _refused(["run", str(TWO_JOBS), "--dry-run", "--out", str(out)], tmp_path)
    assert (
        err == f"error: output folder {out}: cannot be created: {tmp_path / 'notes.txt'} "
        f"is a file, not a folder{HINT}\n"
    )


def test_the_default_output_folder_is_runs_below_the_project_root(tmp_path):
    """A copy of the project whose `runs` is a file: the message names <root>/runs."""
    for folder in ("cells", "objects"):
        shutil.copytree(REPO / folder, tmp_path / folder)
    shutil.copytree(REPO / "tasks", tmp_path / "tasks")
    (tmp_path / "runs").write_text("")
    err = _refused(["plan", str(tmp_path / "tasks" / "refill.yaml")], tmp_path)
    assert err == f"error: output folder {tmp_path / 'runs'}: it is a file, not a folder{HINT}\n"


def test_a_configuration_that_does_not_load_creates_no_run_folder(tmp_path):
    default = BAD_CONFIG.parents[1] / "runs"  # the bad file's project root
    assert not default.exists()
    err = _refused(["run", str(BAD_CONFIG), "--out", str(tmp_path / "runs")], tmp_path)
    assert "bad_refs.yaml:12:14: jobs[0].product: unknown product 'cereal'" in err
    _refused(["plan", str(BAD_CONFIG)], tmp_path)
    assert not (tmp_path / "runs").exists() and not default.exists()


def _unprivileged() -> tuple[str, ...]:
    """A command prefix under which permission bits hold: none for a user, setpriv for root."""
    if os.geteuid() != 0:
        return ()
    setpriv = shutil.which("setpriv")
    if setpriv is None:
        pytest.skip(
            "running as root without setpriv: nothing here makes a folder read-only for root"
        )
    drop = "-dac_override,-dac_read_search"
    return (setpriv, f"--inh-caps={drop}", f"--bounding-set={drop}", "--")


@pytest.mark.parametrize("below", [False, True], ids=["the-folder", "a-folder-below-it"])
def test_a_read_only_output_folder_is_refused_in_one_line(tmp_path, below):
    read_only = tmp_path / "read_only"
    read_only.mkdir()
    read_only.chmod(
        stat.S_IRUSR | stat.S_IXUSR | stat.S_IRGRP | stat.S_IXGRP | stat.S_IROTH | stat.S_IXOTH
    )
    out = read_only / "runs" if below else read_only
    process = shelfbot(["plan", str(TWO_JOBS), "--out", str(out)], prefix=_unprivileged())
    _, err = process.communicate(timeout=120)
    why = (
        f"cannot be created: {read_only} is not writable"
        if below
        else "not writable (permission denied)"
    )
    assert (process.returncode, err) == (EXIT_INVALID, f"error: output folder {out}: {why}{HINT}\n")
    assert list(read_only.iterdir()) == []


def test_output_problem_creates_nothing_and_accepts_a_missing_folder_below_a_writable_one(tmp_path):
    assert output_problem(tmp_path / "a" / "b" / "runs") is None
    assert output_problem(tmp_path) is None
    assert list(tmp_path.iterdir()) == []


def test_new_run_dir_makes_a_fresh_folder_each_time(tmp_path):
    first, second = new_run_dir(tmp_path / "runs"), new_run_dir(tmp_path / "runs")
    assert (
        first != second and first.is_dir() and second.is_dir() and first.parent == tmp_path / "runs"
    )
