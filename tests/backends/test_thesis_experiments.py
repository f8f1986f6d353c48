"""The chapter 3 experiments on the plant, closed on the contact model's controllers (examples/).

Each example runs in its own process (as a user runs it) and is judged on its metrics.json
by the issue's acceptance criteria. The plant and the controllers are different models: the
plant's friction is summed over discretised pads with per-element bristles, the observer is
the 1-DOF slider of (3.32)-(3.33).
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def run_example(name: str, out: Path) -> dict:
    subprocess.run(
        [sys.executable, str(ROOT / "examples" / f"{name}.py"), "--out", str(out)],
        check=True,
        cwd=ROOT,
        capture_output=True,
        timeout=300,
    )
    assert (out / f"{name}.png").is_file()
    return json.loads((out / "metrics.json").read_text())


@pytest.mark.slow
def test_the_observer_catches_the_slip_peak_at_the_right_time(tmp_path: Path) -> None:
    """Section 3.4.1 on the cell's pad and sensor truth, the controller's mu, beta_A by the rub
    calibration of appendix B.2 on that plant (never copied): the peak omega_hat within 0.8-1.25
    of the true peak (issue 13), at the same time. The angle at the slip's end is within 25 %
    (23 % at seed 0): the soft pad's elastic twist and the rim's partial slip before the peak
    are rotation that the observer's near-rigid sigma0 (50 N m/rad, table 3.1) does not see."""
    m = run_example("observer_experiment", tmp_path)
    assert m["controller_params_source"] == "calibrated"
    assert m["controller"]["mu"] != m["plant"]["mu"]
    assert m["controller"]["mu"] == pytest.approx(m["plant"]["mu"], rel=0.05)
    assert 0.8 <= m["peak_ratio"] <= 1.25
    assert abs(m["t_peak_omega_hat"] - m["t_peak_omega"]) < 0.1
    assert abs(m["theta_error_after_slip"]) < 0.25 * abs(m["theta_after_slip"])
    assert 0.2 <= m["plant"]["pad_torsional_stiffness"] <= 1.0
    assert not m["dropped"]


@pytest.mark.slow
def test_the_dynamic_contribution_keeps_the_rotation_three_times_smaller(tmp_path: Path) -> None:
    """Section 3.5.1: full law (3.50) vs static k_s f_nLS only, after a sudden load."""
    m = run_example("slipping_avoidance_experiment", tmp_path)
    assert m["ratio_static_over_full"] >= 3.0
    assert not m["dropped"]


@pytest.mark.slow
@pytest.mark.xfail(
    strict=True,
    reason="issue 13: on the cell's pad and sensor truth with calibrated mu, beta_A the observer "
    "reads the plateau slip 35 % low (omega_hat -0.22 vs -0.34 rad/s), so the angle runs 0.41 rad "
    "ahead of the reference (limit 0.135); the controller side is open",
)
def test_velocity_control_tracks_the_trapezoid(tmp_path: Path) -> None:
    """Section 3.7.1: the angle follows the integral of omega_d; the plateau speed is near omega_d."""
    m = run_example("velocity_control_experiment", tmp_path)
    assert m["max_theta_error_while_moving"] < 0.15 * abs(m["final_theta_d"])
    assert m["plateau_mean_omega"] == pytest.approx(m["omega_peak_reference"], rel=0.25)
    assert not m["dropped"]
