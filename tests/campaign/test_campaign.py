"""A small real campaign: one job in worker processes, campaign.json, a trial alone, a signal.

Every trial plans and executes on the simulator (the visual servo and the push included), so
these take a minute or two each on a shared machine: marked slow.
"""

from __future__ import annotations

import math
import signal

import pytest

from runner.campaign.campaign import CampaignSettings, run_campaign
from runner.campaign.spread import PlanarSpread, Spread
from tests.campaign.conftest import ONE_JOB
from tests.shelfbot_process import (
    process_with_argument,
    shelfbot,
    signal_after,
    strict_load,
    the_run_folder,
)

STORE = Spread(pose=PlanarSpread.from_degrees(0.01, 5), mu=0.15)

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def small(one_job, tmp_path_factory):
    """Three trials of the one-job task on two worker processes, and what they wrote."""
    out = tmp_path_factory.mktemp("campaign")
    seen = []
    settings = CampaignSettings(3, 4, STORE, workers=2)
    result = run_campaign(one_job, settings, out, on_trial=seen.append)
    return result, strict_load(out / "campaign.json"), seen


def test_every_trial_is_reported_once_as_it_finishes(small):
    result, _, seen = small
    assert sorted(t.trial for t in seen) == [0, 1, 2] and not result.interrupted
    assert all(len(t.jobs) == 1 and t.jobs[0].job == "tea_right_top" for t in seen)


def test_campaign_json_holds_each_trial_s_truths_and_consistent_totals(small):
    result, content, _ = small
    head = (content["kind"], content["trials_done"], content["interrupted"])
    assert head == ("campaign", 3, False)
    trials = content["trials"]
    assert [t["name"] for t in trials] == ["trial-0", "trial-1", "trial-2"]
    for t in trials:
        offset = t["variation"]["jobs"]["tea_right_top"]["sim_offset"]
        assert max(abs(v) for v in offset["xyz"]) <= 0.01
        assert abs(offset["rpy"][2]) <= math.radians(5)
        assert t["variation"]["products"]["tea_box"]["mu"] != pytest.approx(0.7, abs=1e-9)
        assert (the_run_folder(result.out / t["name"]) / "report.json").is_file()
        assert t["reproduce"].endswith(f"--variation {result.file}#{t['name']}")
    totals = content["totals"]
    succeeded = sum(j["status"] == "success" for t in trials for j in t["jobs"])
    assert (totals["jobs"], totals["succeeded"]) == (3, succeeded)
    assert totals["wilson_95"][0] <= totals["success_rate"] <= totals["wilson_95"][1]
    assert sum(totals["failures"].values()) == 3 - succeeded
    assert content["per_job"]["tea_right_top"]["jobs"] == 3


def test_a_trial_run_alone_gives_the_same_outcome(small):
    result, content, _ = small
    trial = content["trials"][1]
    code, out, err = _shelfbot(
        [
            "run",
            str(ONE_JOB),
            "--variation",
            f"{result.file}#trial-1",
            "--out",
            str(result.out / "alone"),
        ]
    )
    assert "Traceback" not in err
    report = strict_load(the_run_folder(result.out / "alone") / "report.json")
    alone = [(j["job"], j["status"], j["failure"]) for j in report["jobs"]]
    assert alone == [(j["job"], j["status"], j["failure"]) for j in trial["jobs"]]
    assert code == (0 if trial["success"] else 1)
    trial_report = strict_load(the_run_folder(result.out / "trial-1") / "report.json")
    assert report["jobs"][0]["sim_time"] == pytest.approx(trial_report["jobs"][0]["sim_time"])


def _shelfbot(args: list[str]) -> tuple[int, str, str]:
    process = shelfbot(args)
    out, err = process.communicate(timeout=600)
    return process.returncode, out, err


def test_sigterm_after_the_first_trial_keeps_campaign_json_with_the_trials_done(tmp_path):
    out = tmp_path / "c"
    args = [
        "campaign",
        str(ONE_JOB),
        "--trials",
        "4",
        "--workers",
        "1",
        "--seed",
        "2",
        "--pose-error",
        "0.005",
        "2",
        "--out",
        str(out),
    ]
    code, stdout, err = signal_after(shelfbot(args), "trial-0:", signal.SIGTERM)
    assert code == 143 and "Traceback" not in err
    content = strict_load(out / "campaign.json")
    assert content["interrupted"] is True and content["signal"] == "SIGTERM"
    assert 1 <= content["trials_done"] < 4 and content["totals"]["jobs"] == content["trials_done"]
    assert err.splitlines()[-1].startswith("interrupted by SIGTERM: campaign.json written with")
    assert "1/4 trials" in stdout or "2/4 trials" in stdout
    assert process_with_argument(str(out)) == []  # no worker left running a trial
