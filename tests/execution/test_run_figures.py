"""`shelfbot report RUN_DIR`: the figures of the README's run (the shared `shipped_run`) as PNG
files and its summary; a folder that is not an executed run is refused in one line, exit 2."""

from __future__ import annotations

import json

from typer.testing import CliRunner

from runner.cli import app

PNG = b"\x89PNG\r\n\x1a\n"


def test_report_draws_one_figure_per_job_and_summarises_the_run(shipped_run):
    result = CliRunner().invoke(app, ["report", str(shipped_run.folder)])
    assert result.exit_code == 0, result.output
    assert "4/4 jobs succeeded" in result.output
    figures = sorted((shipped_run.folder / "figures").glob("*.png"))
    assert len(figures) == 4
    for figure in figures:
        data = figure.read_bytes()
        assert data.startswith(PNG) and len(data) > 20_000, figure
    assert result.output.count("figure: ") == 4


def _refused(folder) -> str:
    result = CliRunner().invoke(app, ["report", str(folder)])
    assert result.exit_code == 2, result.output
    assert "Traceback" not in result.output and len(result.output.strip().splitlines()) == 1
    return result.output


def test_report_refuses_a_missing_folder_a_dry_run_and_a_run_without_series(tmp_path):
    assert "not a folder" in _refused(tmp_path / "missing")
    assert "not a run folder" in _refused(tmp_path)
    (tmp_path / "report.json").write_text(json.dumps({"kind": "dry_run"}))
    assert "'dry_run' report" in _refused(tmp_path)
    (tmp_path / "report.json").write_text(json.dumps({"kind": "run", "series": "series.npz"}))
    assert "series.npz: no such file" in _refused(tmp_path)
    (tmp_path / "series.npz").write_text("not an archive")
    assert "not a series file" in _refused(tmp_path)
    assert not (tmp_path / "figures").exists()  # nothing written for a refused folder
