"""Renaming every `iiwa_`/`wsg_` joint and link consistently in the cell's URDF and YAML changes
nothing a user sees: validate passes, `plan` plans the same, `run` ends the same (issue 11).

The shipped cell, its URDF, the products and the pipeline are copied with a one-job task into a
fresh project; in its twin every `iiwa_` becomes `arm_` and every `wsg_` becomes `hand_`. Both
are planned and run by real child processes; the planner is seeded, so their reports must agree
number for number once the twin's names are mapped back.
"""

from __future__ import annotations

import json
import math
import shutil
from pathlib import Path

import pytest

from tests.shelfbot_process import REPO, TIMEOUT, shelfbot

RENAMES = {"iiwa_": "arm_", "wsg_": "hand_"}
JOB = "pb_left_top"  # P_B into the left shelf's top layer: the shortest job of tasks/refill.yaml
# Report keys that measure the computer, not the plan or the run: wall-clock times and places.
MACHINE_KEYS = (
    "planning_time",
    "started",
    "task",
    "wall_time",
    "wall",
    "clocks",
    "real_time_factor",
)


def renamed(text: str) -> str:
    """`text` with every arm and hand prefix renamed."""
    for old, new in RENAMES.items():
        text = text.replace(old, new)
    return text


def one_job_task(text: str) -> str:
    """tasks/refill.yaml's text keeping only the job JOB."""
    head, jobs = text.split("\njobs:\n")
    kept = [block for block in jobs.split("  - name: ") if block.startswith(f"{JOB}\n")]
    return f"{head}\njobs:\n  - name: {kept[0]}"


def project(root: Path, rename) -> Path:
    """A project under `root`: the shipped cell and URDF (text passed through `rename`), the
    products, the pipeline, and the one-job task. Returns the task's path."""
    shutil.copytree(REPO / "objects", root / "objects")
    shutil.copytree(REPO / "tasks" / "pipelines", root / "tasks" / "pipelines")
    (root / "cells" / "urdf").mkdir(parents=True)
    for name in ("action_cube.yaml", "urdf/iiwa7_wsg50.urdf"):
        (root / "cells" / name).write_text(rename((REPO / "cells" / name).read_text()))
    task = root / "tasks" / "one_job.yaml"
    task.write_text(one_job_task((REPO / "tasks" / "refill.yaml").read_text()))
    return task


@pytest.fixture(scope="module")
def tasks(tmp_path_factory) -> tuple[Path, Path]:
    """(the original project's task, its renamed twin's)."""
    return (
        project(tmp_path_factory.mktemp("original"), lambda text: text),
        project(tmp_path_factory.mktemp("renamed"), renamed),
    )


def shelfbot_report(args: list[str], out: Path) -> tuple[int, dict]:
    """Exit code and report.json of `shelfbot ARGS --out OUT`."""
    process = shelfbot([*args, "--out", str(out)])
    _, err = process.communicate(timeout=TIMEOUT)
    [report] = out.glob("*/report.json")
    assert "Traceback" not in err, err
    return process.returncode, json.loads(report.read_text())


def user_view(value, rename=lambda text: text):
    """The report as it says what was planned and done: machine keys dropped, strings renamed."""
    if isinstance(value, dict):
        return {k: user_view(v, rename) for k, v in value.items() if k not in MACHINE_KEYS}
    if isinstance(value, list):
        return [user_view(v, rename) for v in value]
    return rename(value) if isinstance(value, str) else value


def differences(a, b, path: str = "") -> list[str]:
    """Where two report views differ: numbers beyond 1e-9 relative, anything else at all."""
    if isinstance(a, dict) and isinstance(b, dict):
        keys = sorted(set(a) | set(b))
        return [d for k in keys for d in differences(a.get(k), b.get(k), f"{path}.{k}")]
    if isinstance(a, list) and isinstance(b, list) and len(a) == len(b):
        return [d for i, (x, y) in enumerate(zip(a, b)) for d in differences(x, y, f"{path}[{i}]")]
    numbers = all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in (a, b))
    if numbers and math.isclose(a, b, rel_tol=1e-9, abs_tol=1e-12):
        return []
    return [] if a == b else [f"{path}: {a!r} != {b!r}"]


def test_the_renamed_twin_names_no_iiwa_or_wsg_joint_or_link(tasks):
    _, twin = tasks
    for path in (twin.parent.parent / "cells").rglob("*.*"):
        text = path.read_text()
        assert "iiwa_" not in text and "wsg_" not in text, path
    assert "arm_joint_7" in (twin.parent.parent / "cells" / "action_cube.yaml").read_text()


def test_validate_passes_on_both(tasks):
    for task in tasks:
        process = shelfbot(["validate", str(task.parent.parent)])
        out, err = process.communicate(timeout=TIMEOUT)
        assert process.returncode == 0, err


def test_plan_gives_the_same_plans(tasks, tmp_path):
    (code, original), (twin_code, twin) = (
        shelfbot_report(["plan", str(task)], tmp_path / str(i)) for i, task in enumerate(tasks)
    )
    assert code == twin_code == 0
    [job] = original["plan"]["jobs"]
    assert job["feasible"] and job["chosen_grasp"]
    chosen = next(a for a in job["attempts"] if a["grasp"] == job["chosen_grasp"])
    assert [r["name"] for r in chosen["requests"]] == ["R1", "R2", "R3", "R4", "R5"]
    assert differences(user_view(original, renamed), user_view(twin)) == []


@pytest.mark.slow
def test_run_of_one_job_ends_the_same(tasks, tmp_path):
    (code, original), (twin_code, twin) = (
        shelfbot_report(["run", str(task)], tmp_path / str(i)) for i, task in enumerate(tasks)
    )
    assert code == twin_code
    [result] = original["jobs"]
    assert result["status"] == "success", result
    assert differences(user_view(original, renamed), user_view(twin)) == []
