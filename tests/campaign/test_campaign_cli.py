"""`shelfbot campaign` and `run --variation` refuse bad input in one line, exit 2, write nothing."""

from __future__ import annotations

import importlib.util
import json

import pytest

from tests.campaign.conftest import ONE_JOB
from tests.shelfbot_process import shelfbot


def _run(args: list[str]) -> tuple[int, str]:
    process = shelfbot(args)
    _, err = process.communicate(timeout=120)
    return process.returncode, err


@pytest.mark.parametrize(
    ("options", "message"),
    [
        (
            ["--pose-error", "0.01", "-5"],
            "error: --pose-error DEG: must be a finite number >= 0, got -5.0",
        ),
        (
            ["--pick-error", "-0.01", "5"],
            "error: --pick-error M: must be a finite number >= 0, got -0.01",
        ),
    ],
)
def test_a_negative_spread_is_refused_naming_the_option(tmp_path, options, message):
    code, err = _run(["campaign", str(ONE_JOB), *options, "--out", str(tmp_path / "c")])
    assert (code, err.strip()) == (2, message)
    assert not (tmp_path / "c").exists()


RAY = importlib.util.find_spec("ray") is not None


@pytest.mark.skipif(RAY, reason="ray is installed: --ray is valid here")
def test_ray_without_the_extra_is_bad_input_naming_the_extra(tmp_path):
    code, err = _run(["campaign", str(ONE_JOB), "--ray", "local", "--out", str(tmp_path / "c")])
    assert code == 2
    assert err.strip() == "error: --ray local: ray is not installed; pip install 'shelfbot[ray]'"


def test_a_variation_of_another_task_is_refused_with_the_task_s_jobs(tmp_path):
    campaign = tmp_path / "campaign.json"
    variation = {"trial": 0, "seed": 1, "noise_seed": 2, "jobs": {"pb_left_top": {}}}
    trials = {"trials": [{"name": "trial-0", "variation": variation}]}
    campaign.write_text(json.dumps(trials), encoding="utf-8")
    code, err = _run(
        ["run", str(ONE_JOB), "--variation", f"{campaign}#trial-0", "--out", str(tmp_path / "r")]
    )
    assert code == 2 and "Traceback" not in err and len(err.strip().splitlines()) == 1
    assert err.strip().endswith(
        "the variation names jobs pb_left_top the task does not have; "
        "the task's jobs: tea_right_top"
    )
    assert not (tmp_path / "r").exists()
