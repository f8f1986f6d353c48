"""A campaign on a local Ray instance the test starts (`--ray local`), isolated on the loopback.

Ray's servers listen on every interface of the machine whatever address they are given, so
the campaign runs in a private network namespace (`unshare -rn`) that has nothing but the
loopback: its Ray instance is reachable from this machine's own processes in it, from nowhere else.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys

import pytest

from tests.campaign.conftest import ONE_JOB
from tests.shelfbot_process import REPO, TIMEOUT, strict_load

pytest.importorskip("ray", reason="ray is not installed (the extra: pip install 'shelfbot[ray]')")
pytestmark = pytest.mark.slow


def _loopback_only() -> list[str]:
    """The command prefix of a private network namespace with only the loopback up."""
    unshare = shutil.which("unshare")
    if unshare is None or subprocess.run([unshare, "-rn", "true"], capture_output=True).returncode:
        pytest.skip("no private network namespace (unshare -rn) keeping Ray off the network")
    return [unshare, "-rn", "sh", "-c", 'ip link set lo up && exec "$@"', "sh"]


def test_a_campaign_on_a_local_ray_instance_writes_every_trial(tmp_path):
    out = tmp_path / "c"
    path = os.pathsep.join(p for p in (str(REPO), os.environ.get("PYTHONPATH", "")) if p)
    env = dict(os.environ, PYTHONPATH=path, PYTHONUNBUFFERED="1")
    args = [
        sys.executable,
        "-m",
        "runner",
        "campaign",
        str(ONE_JOB),
        "--trials",
        "2",
        "--seed",
        "3",
        "--pose-error",
        "0.005",
        "2",
        "--ray",
        "local",
        "--out",
        str(out),
    ]
    done = subprocess.run(
        [*_loopback_only(), *args],
        cwd=REPO,
        env=env,
        capture_output=True,
        text=True,
        timeout=3 * TIMEOUT,
    )
    assert done.returncode == 0, done.stderr
    content = strict_load(out / "campaign.json")
    assert content["settings"]["ray"] == "local" and content["trials_done"] == 2
    assert sorted(t["name"] for t in content["trials"]) == ["trial-0", "trial-1"]
    assert all(t["run_dir"] and t["jobs"][0]["job"] == "tea_right_top" for t in content["trials"])
    assert "2/2 trials" in done.stdout
