"""Grasp with slipping avoidance: f_n = k_s f_nLS + |C_d(s) ω̂|, eqs. (3.49)–(3.52)."""

from __future__ import annotations

from pydantic import Field

from runner.config.types import PositiveFloat, StrictModel
from runner.execution.exceptions import GraspFailure
from runner.execution.stage_context import StageContext, StageResult
from runner.planning.segment import SLIPPING_AVOIDANCE
from runner.registry import skill
from skills.contact import LimitSurface
from skills.pivoting import GraspControlConfig, ModalGraspController

CLOSING_SPEED = 0.05  # fingers close this fast [m/s] until just short of the product
CLOSING_GAP = 0.004  # ... that is, until the opening is this much wider than the product [m]
CLOSING_TIMEOUT = 3.0  # longest wait for contact [s]


@skill("slipping_avoidance")
class SlippingAvoidance:
    """Close the fingers and hold with the static + dynamic slipping-avoidance force (3.5)."""

    class Params(StrictModel):
        k_s: PositiveFloat = Field(default=1.1, description="Static safety gain k_s on f_nLS (3.50) [-].")
        k_d: PositiveFloat = Field(default=10.0, description="Dynamic gain k_d of C_d(s) (3.51) [N s/rad].")
        p_d: PositiveFloat = Field(default=7.0, description="Pole p_d of C_d(s) [rad/s].")
        z_d: PositiveFloat = Field(default=250.0, description="Zero z_d of C_d(s) [rad/s].")
        contact_force: PositiveFloat = Field(default=0.8, description="Force at which contact is declared [N].")
        approach_force: PositiveFloat = Field(default=1.7, description="Force commanded while closing [N].")
        settle_time: PositiveFloat = Field(default=0.5, description="Hold time before the next stage [s].")

    def run(self, ctx: StageContext) -> StageResult:
        """Close fast to the product, then at the approach force until contact, then hand over to (3.50)."""
        p, loop, backend = ctx.params, ctx.loop, ctx.backend
        width = 2.0 * ctx.held.opening  # the product's extent along the grasp axis [m]
        backend.command_gripper_velocity(-CLOSING_SPEED)
        loop.until(lambda: backend.gripper_state().width <= width + CLOSING_GAP, CLOSING_TIMEOUT)
        backend.command_grasp_force(p.approach_force)
        started = backend.time()
        if not loop.until(lambda: backend.gripper_state().force >= p.contact_force, CLOSING_TIMEOUT):
            raise GraspFailure(f"no contact force {p.contact_force} N within {CLOSING_TIMEOUT} s",
                               backend.time(), width=backend.gripper_state().width)
        contact_time = backend.time() - started
        config = GraspControlConfig.from_configs(ctx.product, ctx.cell, p.k_s, p.k_d, p.p_d, p.z_d)
        controller = ModalGraspController(config, backend.T_grasp_finger, LimitSurface(ctx.cell.pad.k))
        controller.set_modality(SLIPPING_AVOIDANCE)
        loop.controller, loop.holding = controller, True
        ctx.use_world("holding", ctx.held.opening)
        loop.hold(p.settle_time)
        return StageResult(f"contact after {contact_time:.2f} s at {backend.gripper_state().force:.2f} N",
                           {"contact_time": contact_time})
