"""The built-in skills as a pipeline names them: name, one-line summary and stage parameters.

`shelfbot validate` checks a pipeline's stages against these models without importing the
skills themselves, whose planning, simulation, scipy and toppra cost seconds of start-up; the
registry imports a skill's class when it is first used and checks there that its `Params` is
the model declared here. Third-party skills come through the entry-point group
"shelfbot.skills" instead.
"""

from __future__ import annotations

from typing import Literal

from pydantic import Field

from runner.api.config import Name, PositiveFloat, StrictModel
from runner.api.skill import SkillDeclaration
from skills.safety_gain import STATIC_SAFETY_GAIN

DEFAULT_FILTER = "thesis"  # slipping avoidance's C_d; why: skills.slipping_avoidance


class PlannedMoveParams(StrictModel):
    """The parameters of a `planned_move` stage."""

    request: Name = Field(
        description="Which planned request to execute: one a stage of the pipeline declares "
        "(`plan:`), R1..R5 of 4.5 by default."
    )


class VisualServoParams(StrictModel):
    """The parameters of a `visual_servo` stage."""

    gain: PositiveFloat = Field(default=0.8, description="Control gain λ of (4.7) [1/s].")
    runs: int = Field(
        default=3, ge=1, le=10, description="Servo runs in a row (the thesis runs three)."
    )
    tolerance: PositiveFloat = Field(
        default=0.001,
        description="Stop under this 3D feature error: RMS distance "
        "of the matched 3D keypoints to their targets [m].",
    )
    timeout: PositiveFloat = Field(default=10.0, description="Longest duration of one run [s].")
    min_keypoints: int = Field(
        default=8, ge=4, description="Fewest matched keypoints a run may use."
    )
    rate: PositiveFloat = Field(
        default=10.0,
        description="Servo loop rate [Hz]: the loop works on every "
        "(camera rate / rate)-th frame of the camera, at most on each one.",
    )


class InterpolatedMoveParams(StrictModel):
    """The parameters of an `interpolated_move` stage."""

    target: Literal["grasp", "lift"] = Field(
        description="grasp: T_g (4.8) from the servoed pre-grasp; lift: T_l straight up."
    )
    speed: PositiveFloat = Field(default=0.05, description="Translational speed [m/s].")
    angular_speed: PositiveFloat = Field(default=0.5, description="Rotational speed [rad/s].")
    request: Name | None = Field(
        default=None,
        description="The planned request to the same goal, whose end configuration guides the "
        "IK; unset: R2 for the grasp, R3 for the lift.",
    )


class SlippingAvoidanceParams(StrictModel):
    """The parameters of a `slipping_avoidance` stage."""

    k_s: PositiveFloat = Field(
        default=STATIC_SAFETY_GAIN, description="Static safety gain k_s on f_nLS (3.50) [-]."
    )
    dynamic_filter: Literal["thesis", "deployed"] = Field(
        default=DEFAULT_FILTER,
        description="C_d(s) of (3.52): 'thesis' k_d 10, z_d 250, p_d 7 (3.5.1); 'deployed' the "
        "author's p + F(s), p 13, DC gain 35, corner 1.43 rad/s = 13 (s+5.28)/(s+1.43).",
    )
    k_d: PositiveFloat | None = Field(
        default=None,
        description="Dynamic gain k_d of C_d(s) (3.51) [N s/rad]; overrides dynamic_filter's.",
    )
    p_d: PositiveFloat | None = Field(
        default=None, description="Pole p_d of C_d(s) [rad/s]; overrides dynamic_filter's."
    )
    z_d: PositiveFloat | None = Field(
        default=None, description="Zero z_d of C_d(s) [rad/s]; overrides dynamic_filter's."
    )
    contact_force: PositiveFloat = Field(
        default=0.8, description="Force at which contact is declared [N]."
    )
    approach_force: PositiveFloat = Field(
        default=1.7, description="Force commanded while closing [N]."
    )
    settle_time: PositiveFloat = Field(
        default=0.5, description="Hold time before the next stage [s]."
    )


class ReconnectParams(StrictModel):
    """The parameters of a `reconnect` stage."""

    request: Name = Field(
        default="R4",
        description="Planned request to converge onto: one a stage of the pipeline declares.",
    )
    alpha: PositiveFloat = Field(default=3.0, description="Convergence rate α [1/s] of (4.9).")
    tolerance: PositiveFloat = Field(
        default=1e-3,
        description="Stay on the plan's last sample until the command is this close to it [rad].",
    )
    timeout: PositiveFloat = Field(
        default=5.0, description="Longest wait beyond the plan's end [s]."
    )


class SkipParams(StrictModel):
    """The parameters of a `skip` stage."""

    reason: str = Field(min_length=1, description="Why nothing is done, as the report says it.")


class ReleaseParams(StrictModel):
    """The parameters of a `release` stage."""

    force_rate: PositiveFloat = Field(
        default=2.0, description="Force ramp-down rate [N/s] (FACTS: 2 N/s)."
    )
    opening: PositiveFloat = Field(
        default=0.02, description="Extra opening beyond the product width [m]."
    )
    retreat: PositiveFloat = Field(
        default=0.08, description="Retreat distance along −x of the grasp frame, levelled [m]."
    )
    set_down: float | None = Field(
        default=None,
        ge=0.0,
        description=(
            "Lowering onto the board before the release [m]; default: the place pose's hover "
            "(less 1 mm) when the target asks for a tilt, else none."
        ),
    )


class PushParams(StrictModel):
    """The parameters of a `push` stage."""

    distance: PositiveFloat = Field(
        default=0.03, description="Stroke into the facing from the standoff [m]."
    )
    gap: PositiveFloat = Field(
        default=0.005, description="Standoff of the closed pads before the face [m]."
    )
    height: PositiveFloat = Field(
        default=0.04, description="Lowest grasp origin height above the board [m]."
    )
    max_height: PositiveFloat | None = Field(
        default=None,
        description=(
            "Highest push height tried [m]; default: the product's estimated CoM height "
            "(no tipping)."
        ),
    )
    speed: PositiveFloat = Field(default=0.03, description="Push speed [m/s].")


class PivotMoveParams(StrictModel):
    """The parameters of the `pivot_move` motion-planning skill: none; Algorithm 1 takes its
    settings (planner, time limit, seed, clearance) from the task's `planner:` section."""


class RubCalibrationParams(StrictModel):
    """The parameters of the `rub_calibration` tool (`shelfbot calibrate`)."""

    f_n: PositiveFloat = Field(default=5.0, description="Grasp force per pad during the rub [N].")
    speeds: list[PositiveFloat] = Field(
        default=[0.01, 0.02, 0.035, 0.05],
        min_length=2,
        description="Rub speeds, one stroke each [m/s].",
    )
    stroke: PositiveFloat = Field(default=0.008, description="Length of each stroke [m].")
    rest: PositiveFloat = Field(
        default=0.3, description="Rest after each stroke, read for (B.4) [s]."
    )
    grasp: str | None = Field(
        default=None, description="Grasp to rub in (default: the product's first)."
    )


BUILTIN_SKILLS: tuple[SkillDeclaration, ...] = (
    SkillDeclaration(
        "planned_move",
        "skills.planned_move:PlannedMove",
        PlannedMoveParams,
        "Follow a planned request's timed joint trajectory (R1: to the rough pre-grasp; R5: place, "
        "4.3.2).",
    ),
    SkillDeclaration(
        "visual_servo",
        "skills.visual_servo:VisualServo",
        VisualServoParams,
        "Camera twist v = −λ L e (4.7) on matched 3D keypoints, repeated until the error is small.",
        snapshots=True,
    ),
    SkillDeclaration(
        "interpolated_move",
        "skills.interpolated_move:InterpolatedMove",
        InterpolatedMoveParams,
        "Move the grasp frame linearly in translation and by slerp in rotation to a target.",
    ),
    SkillDeclaration(
        "slipping_avoidance",
        "skills.slipping_avoidance:SlippingAvoidance",
        SlippingAvoidanceParams,
        "Close the fingers and hold with the static + dynamic slipping-avoidance force (3.5).",
    ),
    SkillDeclaration(
        "reconnect",
        "skills.reconnect:Reconnect",
        ReconnectParams,
        "q(t) = (q_l − q̂(t)) e^(−α(t−t0)) + q̂(t): converge onto a planned request (4.9).",
    ),
    SkillDeclaration(
        "release",
        "skills.release:Release",
        ReleaseParams,
        "Ramp the grasp force down, open by `opening`, retreat along the approach axis.",
        snapshots=True,
    ),
    SkillDeclaration(
        "skip",
        "skills.skip:Skip",
        SkipParams,
        "Do nothing and say why (the last alternative of a fallback).",
    ),
    SkillDeclaration(
        "push",
        "skills.push:Push",
        PushParams,
        "Close the gripper, push the placed product `distance` into its facing, come back.",
    ),
    SkillDeclaration(
        "pivot_move",
        "skills.pivot_move:PivotMove",
        PivotMoveParams,
        "Move the held object to the pre-place or place pose, pivoting in the fingers when needed "
        "(Alg. 1).",
        role="motion_planning",
    ),
    SkillDeclaration(
        "rub_calibration",
        "skills.rub_calibration:RubCalibration",
        RubCalibrationParams,
        "Translational rub of appendix B.2: μ (B.4) and β_A (B.5) of a product, written back to "
        "its YAML.",
        role="tool",
    ),
)
