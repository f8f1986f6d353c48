"""Grasp with slipping avoidance: f_n = k_s f_nLS + |C_d(s) ω̂|, eqs. (3.49)–(3.52).

C_d is the thesis' (k_d 10, z_d 250, p_d 7) unless a stage asks for the author's deployed filter
(`dynamic_filter: deployed`, FACTS). Measured on the cell's noisy sensors (examples/
dynamic_filter_experiment.py, examples/reliability_experiment.py): the deployed filter carries a
product up with a median 1.9 N instead of 3.4 N (peaks 3.0 against 6.4 N), but in the slow rotation
about the pivot axis of table 4.1 it lets the object turn 0.43 rad against 0.003 rad (the brief
slipping-avoidance spells between the legs no longer stop it) and the fixed-grasp motions 2-3 mrad
against 0.1 mrad. Both give the shipped task the same outcomes. The default stays the thesis'.
"""

from __future__ import annotations

from runner.api import StageContext, StageResult, StageSkill, skill
from runner.api.failures import GraspFailure
from runner.api.motion import SLIPPING_AVOIDANCE
from skills.catalog import SlippingAvoidanceParams
from skills.contact import THESIS_GAINS, DynamicGains, LimitSurfaceCache, deployed_gains
from skills.modal_grasp import GraspControlConfig, ModalGraspController

CLOSING_SPEED = 0.05  # fingers close this fast [m/s] until just short of the product
CLOSING_GAP = 0.004  # ... that is, until the opening is this much wider than the product [m]
CLOSING_TIMEOUT = 3.0  # longest wait for contact [s]


def dynamic_gains(params: SlippingAvoidance.Params) -> DynamicGains:
    """C_d's k_d [N s/rad], z_d, p_d [rad/s]: the named filter's, each overridden where the stage sets it."""
    base = THESIS_GAINS if params.dynamic_filter == "thesis" else deployed_gains()
    return DynamicGains(
        *(base[i] if v is None else v for i, v in enumerate((params.k_d, params.z_d, params.p_d)))
    )


@skill("slipping_avoidance")
class SlippingAvoidance(StageSkill):
    """Close the fingers and hold with the static + dynamic slipping-avoidance force (3.5)."""

    Params = SlippingAvoidanceParams

    def __init__(self, params: SlippingAvoidance.Params) -> None:
        super().__init__(params)
        # One LimitSurface per pad shape k for the whole run (building one takes ~0.25 s); the
        # executor builds a skill instance once per run, so the tables live exactly that long.
        self.surfaces = LimitSurfaceCache()

    def run(self, ctx: StageContext) -> StageResult:
        """Close fast to the product, then at the approach force until contact, then hand over to (3.50)."""
        p = ctx.params
        width = 2.0 * ctx.held.opening  # the product's extent along the grasp axis [m]
        ctx.command_gripper_velocity(-CLOSING_SPEED)
        ctx.until(lambda: ctx.gripper_state().width <= width + CLOSING_GAP, CLOSING_TIMEOUT)
        ctx.command_grasp_force(p.approach_force)
        started = ctx.time()
        if not ctx.until(lambda: ctx.gripper_state().force >= p.contact_force, CLOSING_TIMEOUT):
            raise GraspFailure(
                f"no contact force {p.contact_force} N within {CLOSING_TIMEOUT} s",
                ctx.time(),
                width=ctx.gripper_state().width,
            )
        contact_time = ctx.time() - started
        gains = dynamic_gains(p)
        config = GraspControlConfig.from_configs(
            ctx.product, ctx.cell, p.k_s, gains.k_d, gains.p_d, gains.z_d
        )
        controller = ModalGraspController(
            config, ctx.T_grasp_finger, self.surfaces.get(ctx.cell.pad.k)
        )
        controller.set_modality(SLIPPING_AVOIDANCE)
        ctx.install_controller(controller)
        ctx.use_world("holding", ctx.held.opening)
        ctx.hold(p.settle_time)
        return StageResult(
            f"contact after {contact_time:.2f} s at {ctx.gripper_state().force:.2f} N",
            {"contact_time": contact_time},
        )
