"""A variation: seeded draws within the spread, applied to model copies, read from campaign.json."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from runner.campaign.exceptions import SpreadError, VariationError, VariationMismatchError
from runner.campaign.spread import PlanarSpread, Spread
from runner.campaign.variation import apply, draw, moved
from runner.campaign.variation_file import load_variation
from runner.config.types import Pose

STORE = Spread(
    pose=PlanarSpread.from_degrees(0.01, 5), pick=PlanarSpread.from_degrees(0.02, 3), mu=0.15
)


def test_the_same_seed_and_trial_draw_the_same_variation_and_others_differ(shipped):
    first, again = draw(shipped, STORE, 1, 3), draw(shipped, STORE, 1, 3)
    assert first == again
    assert draw(shipped, STORE, 1, 4) != first and draw(shipped, STORE, 2, 3) != first
    assert first.noise_seed != draw(shipped, STORE, 1, 4).noise_seed


def test_every_draw_lies_within_the_spread_and_fills_it(shipped):
    offsets, shifts, mus = [], [], []
    for trial in range(200):
        v = draw(shipped, STORE, 5, trial)
        for job in shipped.task.jobs:
            truth = v.jobs[job.name]
            offsets.append([*truth.sim_offset.xyz[:2], truth.sim_offset.rpy[2]])
            shifts.append(
                [
                    truth.pick.xyz[0] - job.pick.xyz[0],
                    truth.pick.xyz[1] - job.pick.xyz[1],
                    truth.pick.rpy[2] - job.pick.rpy[2],
                ]
            )
        mus += [v.products[p].mu / shipped.products[p].mu - 1 for p in v.products]
    bounds_of = ((offsets, (0.01, 0.01, math.radians(5))), (shifts, (0.02, 0.02, math.radians(3))))
    for values, bounds in bounds_of:
        extent = np.abs(np.array(values)).max(axis=0)
        assert np.all(extent <= bounds) and np.all(extent > 0.95 * np.array(bounds))
    assert max(abs(m) for m in mus) <= 0.15 + 1e-12 and max(abs(m) for m in mus) > 0.14


def test_unset_bounds_keep_the_files_and_turning_one_on_leaves_the_other_draws(shipped):
    plain = draw(shipped, Spread(), 1, 0)
    assert plain.products == {}
    assert all(t.sim_offset is None and t.pick is None for t in plain.jobs.values())
    assert apply(shipped, plain).task == shipped.task
    pose_only = draw(shipped, Spread(pose=STORE.pose), 1, 0)
    everything = draw(shipped, STORE, 1, 0)
    assert [t.sim_offset for t in pose_only.jobs.values()] == [
        t.sim_offset for t in everything.jobs.values()
    ]


def test_apply_changes_copies_of_the_models_only(shipped):
    v = draw(shipped, STORE, 1, 0)
    varied = apply(shipped, v)
    job = varied.task.jobs[0]
    assert job.sim_offset == v.jobs[job.name].sim_offset and job.pick == v.jobs[job.name].pick
    assert varied.products[job.product].sim.mu == v.products[job.product].mu
    assert varied.products[job.product].mu == shipped.products[job.product].mu  # the belief stays
    assert shipped.task.jobs[0].sim_offset.xyz == [0.008, -0.006, 0]  # the task as loaded
    assert shipped.products[job.product].sim.mu != v.products[job.product].mu


def test_a_variation_of_another_task_is_refused_with_the_task_s_job_names(shipped, one_job):
    v = draw(shipped, STORE, 1, 0)
    with pytest.raises(
        VariationMismatchError, match="pa_right_bottom.*the task's jobs: tea_right_top"
    ):
        apply(one_job, v)


def test_moving_a_quaternion_pose_turns_it_about_the_world_vertical():
    s = math.sin(0.3)
    pick = Pose(xyz=[0.8, 0.1, 0.04], quat=[math.cos(0.3), 0.0, s * 0.6, s * 0.8])
    shift = Pose(xyz=[0.01, -0.02, 0.0], rpy=[0.0, 0.0, 0.2])
    got = moved(pick, shift).matrix()
    Rz = Pose(xyz=[0, 0, 0], rpy=[0, 0, 0.2]).rotation()
    assert np.allclose(got[:3, :3], Rz @ pick.rotation())
    assert np.allclose(got[:3, 3], [0.81, 0.08, 0.04])


def test_a_negative_bound_is_refused_naming_the_option():
    with pytest.raises(SpreadError, match="--pose-error DEG: must be a finite number >= 0, got -5"):
        PlanarSpread.from_degrees(0.01, -5, "--pose-error")


def _campaign_file(tmp_path, trials: list) -> str:
    path = tmp_path / "campaign.json"
    path.write_text(json.dumps({"kind": "campaign", "trials": trials}), encoding="utf-8")
    return str(path)


def test_a_variation_reads_back_from_campaign_json(shipped, tmp_path):
    v = draw(shipped, STORE, 1, 2)
    stored = v.model_dump(mode="json", exclude_none=True)
    path = _campaign_file(tmp_path, [{"name": "trial-2", "variation": stored}])
    assert load_variation(f"{path}#trial-2") == v


@pytest.mark.parametrize(
    ("content", "ref", "message"),
    [
        (None, "{path}#trial-1", "cannot read .*No such file"),
        ([], "{path}", "expected FILE#trial-N"),
        (
            [{"name": "trial-0", "variation": {}}],
            "{path}#trial-1",
            "no trial 'trial-1'; trials: trial-0",
        ),
        (
            [{"name": "trial-0", "variation": {"trial": 0, "seed": 1}}],
            "{path}#trial-0",
            "variation.noise_seed: missing required field 'noise_seed'",
        ),
        (
            [
                {
                    "name": "trial-0",
                    "variation": {
                        "trial": 0,
                        "seed": 1,
                        "noise_seed": 3,
                        "jobs": {"a": {"pick": 1}},
                    },
                }
            ],
            "{path}#trial-0",
            "variation.jobs.a.pick: expected a mapping, got 1",
        ),
    ],
)
def test_a_bad_reference_is_one_error_saying_what_is_wrong(tmp_path, content, ref, message):
    missing = str(tmp_path / "missing.json")
    path = _campaign_file(tmp_path, content) if content is not None else missing
    with pytest.raises(VariationError, match=message):
        load_variation(ref.format(path=path))


def test_a_file_that_is_not_a_campaign_is_named(tmp_path):
    path = tmp_path / "report.json"
    path.write_text('{"kind": "run"}', encoding="utf-8")
    with pytest.raises(VariationError, match="no campaign.json"):
        load_variation(f"{path}#trial-0")
