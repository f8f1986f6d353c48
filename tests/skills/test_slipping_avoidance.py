"""The slipping_avoidance skill's parameters: which C_d (3.52) a pipeline stage gets."""

from __future__ import annotations

import pydantic
import pytest

from skills.contact import THESIS_GAINS, deployed_gains
from skills.slipping_avoidance import SlippingAvoidance, dynamic_gains

Params = SlippingAvoidance.Params


def test_a_stage_names_the_thesis_or_the_deployed_filter() -> None:
    assert dynamic_gains(Params(dynamic_filter="thesis")) == THESIS_GAINS
    assert dynamic_gains(Params(dynamic_filter="deployed")) == deployed_gains()


def test_explicit_gains_override_the_named_filter_one_by_one() -> None:
    gains = dynamic_gains(Params(dynamic_filter="deployed", k_d=10.0))
    assert gains.k_d == 10.0 and (gains.z_d, gains.p_d) == (
        deployed_gains().z_d,
        deployed_gains().p_d,
    )


def test_an_unknown_filter_is_a_config_error() -> None:
    with pytest.raises(pydantic.ValidationError):
        Params(dynamic_filter="fast")


def test_the_skill_owns_one_limit_surface_per_k_for_all_its_jobs() -> None:
    skill = SlippingAvoidance(Params())
    assert skill.surfaces.get(4.0) is skill.surfaces.get(4.0)
    assert SlippingAvoidance(Params()).surfaces.get(4.0) is not skill.surfaces.get(4.0)
