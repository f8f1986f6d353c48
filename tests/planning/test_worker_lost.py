"""A planning worker killed mid-plan (as the kernel's OOM killer would) is a named planning error."""

from __future__ import annotations

import os
import signal
import time

from tests.shelfbot_process import (
    TWO_JOBS,
    process_with_argument,
    shelfbot,
    strict_load,
    the_run_folder,
)


def test_a_killed_planning_worker_ends_the_run_with_a_named_error_and_a_report(tmp_path):
    process = shelfbot(["run", str(TWO_JOBS), "--workers", "2", "--out", str(tmp_path)])
    seen = []
    for line in process.stderr:
        seen.append(line)
        if "planned pb_left_top" in line:  # the second job is now in the workers
            break
    time.sleep(0.2)
    workers = [pid for pid in process_with_argument(str(tmp_path)) if pid != process.pid]
    assert workers, "".join(seen)
    os.kill(workers[0], signal.SIGKILL)
    _, err = process.communicate(timeout=180)
    err = "".join(seen) + err
    assert process.returncode == 1, err
    assert "Traceback" not in err
    assert "a planning worker died while planning job 'crackers_left_bottom'" in err
    report = strict_load(the_run_folder(tmp_path) / "report.json")
    assert report["success"] is False
