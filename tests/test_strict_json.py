"""Strict JSON: non-finite numbers become null with a `<name>_reason` beside them, never NaN."""

from __future__ import annotations

import json
import stat

import numpy as np
import pytest

from runner.strict_json import Undefined, dumps, number, strict, write_json
from tests.shelfbot_process import strict_load


def test_non_finite_numbers_become_null_with_a_reason_beside_them():
    assert strict({"a": float("nan"), "b": float("inf"), "c": -float("inf"), "d": 1.5, "e": 3}) == {
        "a": None,
        "b": None,
        "c": None,
        "d": 1.5,
        "e": 3,
        "a_reason": "not finite: nan",
        "b_reason": "not finite: inf",
        "c_reason": "not finite: -inf",
    }


def test_the_producer_says_why_a_number_has_no_value():
    clocks = {
        "real_time_factor": number(float("nan"), "nothing executed"),
        "sim_time": number(2.0, "never used"),
    }
    assert strict(clocks) == {
        "real_time_factor": None,
        "real_time_factor_reason": "nothing executed",
        "sim_time": 2.0,
    }


def test_lists_name_the_indices_and_nested_dicts_carry_their_own_reasons():
    content = {
        "f_n": [1.0, np.nan, 2.0, np.float32("inf")],
        "q": [[0.0, np.nan], [1.0, 2.0]],
        "jobs": [{"peak": np.float64("nan")}],
        "flags": [True, False, None],
    }
    assert strict(content) == {
        "f_n": [1.0, None, 2.0, None],
        "f_n_reason": "not finite at [1, 3]",
        "q": [[0.0, None], [1.0, 2.0]],
        "q_reason": "not finite at [0]",
        "jobs": [{"peak": None, "peak_reason": "not finite: nan"}],
        "flags": [True, False, None],
    }


def test_a_reason_the_producer_wrote_is_kept():
    assert strict({"x": Undefined("computed"), "x_reason": "mine"}) == {
        "x": None,
        "x_reason": "mine",
    }


def test_dumps_parses_in_a_strict_reader_and_leaves_the_input_alone():
    content = {"x": float("nan"), "nested": {"y": [float("inf")]}}
    text = dumps(content, indent=2)
    refuse = {"parse_constant": lambda c: pytest.fail(f"{c} in strict JSON")}
    assert json.loads(text, **refuse) == {
        "x": None,
        "x_reason": "not finite: nan",
        "nested": {"y": [None], "y_reason": "not finite at [0]"},
    }
    assert np.isnan(content["x"]) and np.isinf(content["nested"]["y"][0])


def test_write_json_replaces_the_file_whole_and_readable_by_all(tmp_path):
    path = write_json(tmp_path / "report.json", {"rate": Undefined("nothing executed")})
    assert strict_load(path) == {"rate": None, "rate_reason": "nothing executed"}
    assert stat.S_IMODE(path.stat().st_mode) == 0o644
    assert [p.name for p in tmp_path.iterdir()] == ["report.json"]


def test_a_report_that_does_not_fit_on_disk_is_a_named_error_leaving_nothing(tmp_path):
    """A full disk, simulated by a file-size limit (EFBIG, as ENOSPC would fail the same write)."""
    import resource
    import signal

    from runner.exceptions import FileWriteError
    from runner.strict_json import write_json

    target = tmp_path / "report.json"
    limits = resource.getrlimit(resource.RLIMIT_FSIZE)
    previous = signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # the write fails instead of killing
    resource.setrlimit(resource.RLIMIT_FSIZE, (1024, limits[1]))
    try:
        with pytest.raises(FileWriteError) as failure:
            write_json(target, {"samples": list(range(10_000))})
    finally:
        resource.setrlimit(resource.RLIMIT_FSIZE, limits)
        signal.signal(signal.SIGXFSZ, previous)
    assert str(failure.value).startswith(f"cannot write {target}: File too large")
    assert list(tmp_path.iterdir()) == []
