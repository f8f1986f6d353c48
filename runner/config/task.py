"""A task: which cell, which products, which pipeline, and the jobs to do."""

from __future__ import annotations

from typing import Literal

from pydantic import Field

from runner.config.file_ref import FileRef, FolderRef
from runner.config.types import (
    Name,
    NonNegativeFloat,
    Pose,
    PositiveFloat,
    StrictModel,
    unique_names,
)

# The geometric planners of the OMPL 2 Python bindings a task may name: the one list, which
# runner.planning.motion_planner instantiates by name (ompl.geometric.<name>). Not PRM, PRMstar:
# with the Python termination condition their solve() never returns, idle (they grow the
# roadmap in a second thread; seen as a deadlock that even time_limit cannot end).
PLANNERS = (
    "RRTConnect",
    "RRT",
    "RRTstar",
    "InformedRRTstar",
    "SORRTstar",
    "AORRTC",
    "KPIECE1",
    "BKPIECE1",
    "LBKPIECE1",
    "FMT",
    "BFMT",
    "BITstar",
)


class ClearanceConfig(StrictModel):
    """Distance kept from the cell on the transfer moves R1 and R4 (4.5) [m].

    At execution the arm is still converging onto R4 (exponential reconnection, 4.9) after the
    servo moved the grasp to the product's real pose, so the held product and the wrist run up to
    the servo's correction (~1 cm) off the planned path; with zero clearance they grazed shelves.
    The approach, lift and place moves (R2, R3, R5) start or end in contact and keep none.
    Planning converts it once into the collision world's `runner.world.Clearance`
    (`Clearance.from_config`).
    """

    held_object: NonNegativeFloat = Field(default=0.01, description="Held product to fixtures [m].")
    robot: NonNegativeFloat = Field(
        default=0.01, description="Robot links to fixtures and products [m]."
    )


class PoseUncertainty(StrictModel):
    """How far a product may stand off its rough pick pose, and the joint margin kept for that.

    The planner checks each grasp's approach and lift at the corners of this spread (T_rough_true
    = translation ±xy in x and y, rotation ±yaw about z) and prefers a grasp and an arm
    configuration that reach all of them with every joint at least `joint_margin` inside its limits:
    the visual servo's correction then cannot push the lift over a limit.
    """

    xy: NonNegativeFloat = Field(default=0.01, description="Spread in x and y, each way [m].")
    yaw: NonNegativeFloat = Field(
        default=0.087, le=0.8, description="Yaw spread about z, each way [rad]."
    )
    joint_margin: NonNegativeFloat = Field(
        default=0.02, le=0.5, description="Distance to the joint limits kept over the spread [rad]."
    )


class PlannerConfig(StrictModel):
    """How every motion request of the task is planned.

    The OMPL request settings in it (planner, iterations, time_limit, seed, pivot_speed) are
    converted once into `runner.planning.motion_planner.PlannerSettings.from_config`, which every
    planner of a run uses (the task planner and homing alike).
    """

    # BKPIECE1: searched from all IK goals at once (motion_planner), it solved every R4 query of
    # bench/bench_planning_peers.py in 2000 iterations (70 of 70 over two seeds), RRTConnect 58.
    planner: Literal[PLANNERS] = Field(default="BKPIECE1", description="OMPL geometric planner.")
    # 2000: a larger budget changes only the searches that fail at 2000 (the crackers' R4 in
    # about 1 seed of 5), which the `attempts` retries with fresh seeds answer already;
    # bench/bench_planning_peers.py --iterations N measures the trade.
    iterations: int = Field(
        default=2000,
        ge=1,
        description="Planner iterations per request: the reproducible "
        "search budget (same seed, same plan).",
    )
    time_limit: PositiveFloat = Field(
        default=30.0,
        description="Wall-clock guard per request against a hung "
        "search [s]; reaching it is load-dependent.",
    )
    clearance: ClearanceConfig = Field(
        default_factory=ClearanceConfig, description="Clearance on the transfer moves R1, R4."
    )
    # 4, not 2: in a campaign with the rough pick pose 1 cm / 5 deg off, the crackers' R4 to the
    # left shelf's bottom ran out of two 2000-iteration searches in 3 of 25 trials; fresh seeds
    # are tried only after a timeout, so a request that plans at once plans exactly as before
    attempts: int = Field(
        default=4, ge=1, description="Attempts per request (fresh seeds) before it fails."
    )
    selection: Literal["first_feasible", "shortest", "fastest"] = Field(
        default="first_feasible",
        description="Which grasp's plan is chosen (4.3: the first feasible).",
    )
    workers: int = Field(
        default=1, ge=1, description="Worker processes planning grasp candidates in parallel."
    )
    seed: int = Field(
        default=0, ge=0, description="Seed of every random choice (IK restarts, sampling)."
    )
    lift_height: PositiveFloat = Field(
        default=0.10, description="Lift above the pick pose (T_l, 4.3) [m]."
    )
    preplace_offset: PositiveFloat = Field(
        default=0.08, description="Pre-place back-off out of the facing [m]."
    )
    preplace_rise: NonNegativeFloat = Field(
        default=0.02, description="Pre-place height above the place pose [m]."
    )
    pose_uncertainty: PoseUncertainty = Field(
        default_factory=PoseUncertainty,
        description="Spread of the true product pose around its rough pick pose that the approach "
        "and the lift must hold up to, with joint margin.",
    )
    pivot_speed: PositiveFloat | None = Field(
        default=None,
        description="Virtual-joint speed limit of a gripper pivot [rad/s], capped by the robot's "
        "(runner.robot.PIVOT_SPEED); unset: the robot's.",
    )


class PlaceTarget(StrictModel):
    """Where a product goes: a facing of a shelf layer (or the top of a desk)."""

    fixture: Name = Field(description="Fixture name in the cell.")
    layer: Name | None = Field(default=None, description="Shelf layer; required for shelves.")
    facing: Name | None = Field(
        default=None, description="Facing of the layer; required for shelves."
    )
    tilt: float = Field(
        default=0.0, ge=-1.6, le=1.6, description="Place tilt about the grasp axis [rad] (4.4.3)."
    )
    at: Pose | None = Field(
        default=None,
        description="On a tray, desk or box only: where on its top the product stands, "
        "T_top_object [m, rad] (the top's frame: its centre, the fixture's axes); default the "
        "centre.",
    )


class Job(StrictModel):
    """Pick one product from its rough pose and place it at its target."""

    name: Name = Field(description="Job name, unique in the task.")
    product: Name = Field(description="Product name from the library.")
    pick: Pose = Field(
        description="Rough pose of the product in the world, T_world_object (4.3: T̂_j^b)."
    )
    place: PlaceTarget = Field(
        description="Where the product goes: a shelf, layer and facing (or a desk's top)."
    )
    sim_offset: Pose | None = Field(
        default=None,
        description="Simulator only: where the product really stands, T_rough_true, relative to "
        "the rough pick pose (what visual servoing has to find).",
    )


class StockItem(StrictModel):
    """A product already standing in a facing (an obstacle for the planner)."""

    product: Name = Field(description="Product name from the library.")
    fixture: Name = Field(description="Shelf name.")
    layer: Name = Field(description="Shelf layer.")
    facing: Name = Field(description="Facing of the layer.")


class TaskConfig(StrictModel):
    """A task: one YAML file in tasks/."""

    kind: Literal["task"] = Field(description="Always 'task'.")
    name: Name = Field(description="Task name.")
    cell: FileRef = Field(description="Cell YAML, relative to this file.")
    pipeline: FileRef = Field(description="Pipeline YAML, relative to this file.")
    products: list[FolderRef] = Field(
        min_length=1, description="Product YAML files or folders of them."
    )
    planner: PlannerConfig = Field(
        default_factory=PlannerConfig, description="How every motion request is planned (4.5)."
    )
    stock: list[StockItem] = Field(
        default_factory=list, description="Products already on the shelves."
    )
    jobs: list[Job] = Field(min_length=1, description="Jobs, executed in order.")

    _unique_jobs = unique_names("jobs", "job")
