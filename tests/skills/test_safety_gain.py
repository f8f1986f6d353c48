"""The static safety gain k_s: one default (FACTS: the deployed 1.1), taken by every controller
config and the slipping-avoidance stage; a pipeline stage's k_s overrides it."""

from __future__ import annotations

from pathlib import Path

from runner.config import ConfigLoader
from runner.registry import SkillRegistry
from skills.catalog import SlippingAvoidanceParams
from skills.contact import PivotingConfig, SlippingAvoidanceConfig, VelocityControlConfig
from skills.modal_grasp import GraspControlConfig
from skills.safety_gain import STATIC_SAFETY_GAIN

ROOT = Path(__file__).resolve().parents[2]


def test_the_default_is_the_deployed_gain():
    assert STATIC_SAFETY_GAIN == 1.1


def test_every_controller_config_and_the_stage_default_to_it():
    defaults = [
        SlippingAvoidanceConfig().k_s,
        PivotingConfig().k_s,
        VelocityControlConfig().k_s,
        SlippingAvoidanceParams().k_s,
    ]
    assert defaults == [STATIC_SAFETY_GAIN] * 4


def test_a_stage_s_k_s_reaches_both_modalities_of_the_grasp_controller():
    loaded = ConfigLoader(SkillRegistry.default()).load_task(ROOT / "tasks" / "refill.yaml")
    product = loaded.products["P_B"]
    config = GraspControlConfig.from_configs(product, loaded.cell, 1.3, 10.0, 7.0, 250.0)
    assert config.slipping_avoidance.k_s == 1.3 and config.pivoting.k_s == 1.3
