"""The typed StageResult of the skill contract: what a stage may report."""

from __future__ import annotations

import numpy as np
import pytest

from runner.api import StageResult, StageResultError, Undefined


def test_metrics_are_frozen_plain_values_numpy_scalars_included():
    result = StageResult(
        "ok",
        {
            "error": np.float64(0.002),
            "converged": np.bool_(True),
            "runs": 2,
            "placement": {"facing": "left/top/center", "offset": None},
        },
    )
    assert result.metrics["converged"] is True and type(result.metrics["error"]) is float
    with pytest.raises(TypeError):
        result.metrics["runs"] = 3
    with pytest.raises(TypeError):
        result.metrics["placement"]["offset"] = 1.0


def test_a_metric_that_is_no_reading_is_refused_naming_it():
    with pytest.raises(StageResultError, match=r"'names': \['a', 'b'\]"):
        StageResult("bad", {"names": ["a", "b"]})
    with pytest.raises(StageResultError, match=r"'nested'"):
        StageResult("bad", {"nested": {"group": {"x": 1.0}}})


def test_vectors_and_undefined_numbers_are_readings():
    result = StageResult(
        "ok", {"placement": {"xyz": np.array([0.3, 0.5, 0.45]), "moved": Undefined("no view")}}
    )
    assert result.metrics["placement"]["xyz"] == (0.3, 0.5, 0.45)
    assert result.metrics["placement"]["moved"].reason == "no view"


def test_the_object_pose_must_be_a_finite_transform():
    with pytest.raises(StageResultError, match=r"\(3, 3\)"):
        StageResult("bad", T_base_object=np.eye(3))
    T = StageResult("ok", T_base_object=np.eye(4)).T_base_object
    assert T.shape == (4, 4) and not T.flags.writeable
