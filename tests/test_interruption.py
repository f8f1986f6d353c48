"""SIGINT and SIGTERM at several moments of `run` and `run --dry-run`, sent to a real `shelfbot`.

Each case waits for a progress line on stderr, signals, and then reads what is left: exit code
128 + the signal, a report.json that strict JSON readers accept, saying `interrupted` and by
which signal, with the jobs planned before it, and a recording `rerun rrd verify` accepts.
"""

from __future__ import annotations

import os
import signal
import time

import pytest

from runner.interruption import (
    Interrupted,
    arm,
    deferred,
    exit_code,
    hold,
    ignore_late,
    install,
    run_then_finish,
    signal_name,
)
from tests.shelfbot_process import (
    TWO_JOBS,
    process_with_argument,
    rerun_verify,
    shelfbot,
    signal_after,
    strict_load,
    the_run_folder,
)

RUN_DONE = "interrupted by {}: report and recording written"


def _interrupted(tmp_path, args: list[str], marker: str, signum: int, **popen) -> tuple[dict, str]:
    """Run shelfbot ARGS --out tmp_path, signal it at marker; the report and stderr, once checked."""
    code, _, err = signal_after(
        shelfbot([*args, "--out", str(tmp_path)], **popen),
        marker,
        signum,
        group=popen.get("start_new_session", False),
    )
    assert code == 128 + signum, err
    assert "Traceback" not in err
    folder = the_run_folder(tmp_path)
    report = strict_load(folder / "report.json")
    recording = folder / report["recording"]
    verified = rerun_verify(recording)
    assert verified.returncode == 0, verified.stderr
    assert report["interrupted"] is True and report["signal"] == signal.Signals(signum).name
    return report, err


def _planned(report: dict) -> list[str]:
    return [job["job"] for job in report["plan"]["jobs"]]


def test_sigterm_while_planning_a_run_keeps_the_first_job_plan_and_executes_nothing(tmp_path):
    report, err = _interrupted(
        tmp_path, ["run", str(TWO_JOBS)], "planned pb_left_top", signal.SIGTERM
    )
    assert _planned(report) == ["pb_left_top"] and report["jobs"] == []
    assert report["clocks"]["real_time_factor"] is None
    assert report["clocks"]["real_time_factor_reason"] == "nothing executed"
    assert err.splitlines()[-1] == RUN_DONE.format("SIGTERM")


def test_sigint_while_executing_marks_the_job_interrupted_by_sigint(tmp_path):
    report, err = _interrupted(
        tmp_path, ["run", str(TWO_JOBS)], "pb_left_top: lift (", signal.SIGINT
    )
    assert _planned(report) == ["pb_left_top", "crackers_left_bottom"]
    assert [(j["job"], j["status"], j["message"]) for j in report["jobs"]] == [
        ("pb_left_top", "interrupted", "interrupted by SIGINT")
    ]
    assert report["clocks"]["sim_time"] > 0 and report["clocks"]["real_time_factor"] > 0
    assert err.splitlines()[-1] == RUN_DONE.format("SIGINT")


def test_sigint_while_a_dry_run_plans_records_the_jobs_planned_so_far(tmp_path):
    report, err = _interrupted(
        tmp_path, ["run", str(TWO_JOBS), "--dry-run"], "planned pb_left_top", signal.SIGINT
    )
    assert report["kind"] == "dry_run" and not report["feasible"]
    assert (report["jobs_planned"], report["jobs"], _planned(report)) == (1, 2, ["pb_left_top"])
    assert err.splitlines()[-1] == (
        "interrupted by SIGINT with 1 of 2 job(s) planned: report and recording written"
    )


def test_sigterm_while_a_dry_run_writes_its_recording_keeps_the_whole_plan(tmp_path):
    report, _ = _interrupted(tmp_path, ["plan", str(TWO_JOBS)], "writing plan.rrd", signal.SIGTERM)
    assert _planned(report) == ["pb_left_top", "crackers_left_bottom"]
    assert report["plan"]["feasible"] and report["jobs_planned"] == 2


def test_a_second_signal_soon_after_the_first_changes_nothing(tmp_path):
    """Ctrl-C, then SIGTERM 50 ms later (while recording): the first is reported and exited with."""
    process = shelfbot(["plan", str(TWO_JOBS), "--out", str(tmp_path)])
    for line in process.stderr:
        if "planned pb_left_top" in line:
            process.send_signal(signal.SIGINT)
            time.sleep(0.05)
            process.send_signal(signal.SIGTERM)
            break
    _, err = process.communicate(timeout=180)
    assert process.returncode == 130 and "Traceback" not in err
    folder = the_run_folder(tmp_path)
    report = strict_load(folder / "report.json")
    assert (report["signal"], _planned(report)) == ("SIGINT", ["pb_left_top"])
    assert rerun_verify(folder / "plan.rrd").returncode == 0


@pytest.mark.parametrize(
    "signum", [signal.SIGINT, signal.SIGTERM], ids=["ctrl-c-to-the-group", "sigterm"]
)
def test_planning_workers_end_with_the_run_and_print_no_traceback(tmp_path, signum):
    """With --workers 2: Ctrl-C reaches the whole process group, SIGTERM only the parent."""
    report, _ = _interrupted(
        tmp_path,
        ["run", str(TWO_JOBS), "--workers", "2"],
        "planned pb_left_top",
        signum,
        start_new_session=signum == signal.SIGINT,
    )
    assert _planned(report) == ["pb_left_top"]
    assert process_with_argument(str(tmp_path)) == []


@pytest.mark.parametrize(
    "args, delay",
    [(["run"], 0.3), (["run", "--dry-run"], 0.3), (["plan"], 0.9)],
    ids=["run-at-0.3s", "dry-run-at-0.3s", "plan-at-0.9s"],
)
def test_sigterm_while_the_command_starts_still_leaves_a_report_and_a_recording(
    tmp_path, args, delay
):
    """No marker: the signal lands while the command imports, loads its files or makes its folder.

    It is held until the run folder exists, then stops the run there (nothing planned, or the
    jobs planned by then).
    """
    process = shelfbot([*args, str(TWO_JOBS), "--out", str(tmp_path)])
    time.sleep(delay)
    process.send_signal(signal.SIGTERM)
    _, err = process.communicate(timeout=180)
    assert process.returncode == 143, err
    assert "Traceback" not in err
    folder = the_run_folder(tmp_path)
    report = strict_load(folder / "report.json")
    assert report["interrupted"] is True and report["signal"] == "SIGTERM"
    assert rerun_verify(folder / report["recording"]).returncode == 0


@pytest.fixture
def restored():
    """The handlers of this process restored after the test."""
    previous = {s: signal.getsignal(s) for s in (signal.SIGINT, signal.SIGTERM)}
    yield
    for number, handler in previous.items():
        signal.signal(number, handler)


def test_a_signal_held_at_start_up_is_raised_when_the_command_arms(restored):
    hold()
    os.kill(os.getpid(), signal.SIGTERM)
    held_through = True  # hold() remembers it: nothing is raised here
    with pytest.raises(Interrupted) as raised:
        arm()
    assert held_through and signal_name(raised.value) == "SIGTERM"
    arm()  # armed already: nothing held, nothing raised


def test_arm_leaves_a_library_callers_handlers_alone(restored):
    signal.signal(signal.SIGTERM, signal.SIG_IGN)
    arm()
    assert signal.getsignal(signal.SIGTERM) is signal.SIG_IGN


@pytest.fixture
def installed():
    """shelfbot's handlers in this process, the previous ones restored afterwards."""
    previous = {s: signal.getsignal(s) for s in (signal.SIGINT, signal.SIGTERM)}
    install()
    yield
    for number, handler in previous.items():
        signal.signal(number, handler)


def test_sigterm_is_raised_as_a_keyboard_interrupt_naming_it(installed):
    with pytest.raises(KeyboardInterrupt) as raised:
        os.kill(os.getpid(), signal.SIGTERM)
        time.sleep(1)  # the handler runs at the next bytecode; never reached
    assert isinstance(raised.value, Interrupted) and signal_name(raised.value) == "SIGTERM"
    assert exit_code("SIGTERM") == 143 and exit_code(signal_name(KeyboardInterrupt())) == 130


def test_signals_inside_deferred_are_held_and_the_handlers_restored(installed):
    with deferred() as held:
        os.kill(os.getpid(), signal.SIGINT)
        os.kill(os.getpid(), signal.SIGTERM)
        written = True
    assert written and held.signal == "SIGINT"
    with pytest.raises(Interrupted):
        os.kill(os.getpid(), signal.SIGTERM)
        time.sleep(1)


def test_run_then_finish_finishes_whole_and_reports_the_first_signal(installed):
    steps = []

    def work():
        os.kill(os.getpid(), signal.SIGTERM)
        steps.append("never")

    def finish(name):
        os.kill(os.getpid(), signal.SIGINT)  # a second signal: held until finish is done
        steps.append(f"finished after {name}")

    assert run_then_finish(work, finish) == "SIGTERM"
    assert steps == ["finished after SIGTERM"]


def test_a_signal_while_a_job_is_recorded_waits_until_the_record_is_whole(installed):
    from runner.execution.job_sequence import recorded  # the guard around rerun's native calls

    logged = []

    def log(job: str) -> None:
        os.kill(os.getpid(), signal.SIGTERM)
        logged.append(job)

    assert recorded(log, "pa_right_bottom") == "SIGTERM"
    assert logged == ["pa_right_bottom"]


def test_a_signal_after_the_command_has_ended_changes_nothing(installed):
    ignore_late()  # what the console script does once the command's exit code is decided
    os.kill(os.getpid(), signal.SIGTERM)
    os.kill(os.getpid(), signal.SIGINT)
    time.sleep(0.05)  # a handler would have run by now (and raised Interrupted)
    assert signal.getsignal(signal.SIGTERM) == signal.SIG_IGN
