import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.slow
def test_example_writes_figures_and_metrics(tmp_path):
    subprocess.run(
        [sys.executable, str(ROOT / "examples" / "limit_surface.py"), "--out", str(tmp_path)],
        check=True,
        cwd=ROOT,
        capture_output=True,
        timeout=300,
    )
    for name in ("fig_2_5_normalized_ls.png", "fig_2_6_ls_functions.png", "fig_2_8_sigma.png"):
        assert (tmp_path / name).stat().st_size > 10_000
    metrics = json.loads((tmp_path / "metrics.json").read_text())
    assert metrics["all_within_requirement"] is True
    assert set(metrics["fast_vs_reference"]) == {"2.0", "4.0", "inf"}
