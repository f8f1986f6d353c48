"""The layout a shelfbot recording opens with: the cell in 3D, the camera, the thesis' plots.

Shipped in every `.rrd` (run.rrd and plan.rrd), so the viewer does not guess the layout. The
entity paths the views show are named here and logged by runner.recording and its users.
"""

from __future__ import annotations

import rerun.blueprint as rrb

WORLD = "world"
CAMERA = "world/camera/image"  # the eye-in-hand pinhole: RGB and depth, placed in the cell
REFERENCE = "reference"  # the product's reference view of the chosen pre-grasp
FORCE = "series/force"  # grasp force f_n, f_nd, k_s f_nLS, f_nP, f_t [N] (figs. 3.7, 4.21)
SLIP = "series/slip"  # ω̂ [rad/s], c̃ [-]
PIVOT = "series/pivot"  # pivot angle planned vs measured [rad], the virtual joint's speed
JOINTS = "series/joints"  # commanded and measured arm joints [rad] (fig. 4.19)
MODALITY = "series/modality"  # 0 slipping avoidance, 1 pivoting
STAGES = "log/stages"  # stage spans: the running stage (state timeline) and a text log
WRENCHES = "world/tactile"  # the pads' measured forces as arrows at the pad frames
CANDIDATES = "log/candidates"  # grasp candidates the planner rejected, and why


EYE = rrb.EyeControls3D(  # beyond the tray and above it, looking back at the robot [m]
    position=(2.1, 0.5, 1.5), look_target=(0.35, 0.0, 0.25), eye_up=(0.0, 0.0, 1.0)
)


def blueprint(executed: bool, robot: str) -> rrb.Blueprint:
    """The shipped layout; `executed` False (a dry run) leaves out the camera and the grasp plots.

    robot: the URDF tree's entity (runner.robot_tree), whose collision shapes start hidden (the
    visual ones show the same links)."""
    plots = [rrb.TimeSeriesView(origin=PIVOT, name="pivot angle [rad]")]
    if executed:
        plots = [
            rrb.TimeSeriesView(origin=FORCE, name="grasp force [N]"),
            rrb.TimeSeriesView(origin=SLIP, name="slip: ω̂ [rad/s], c̃ [-]"),
            *plots,
        ]
    plots += [
        rrb.TimeSeriesView(origin=MODALITY, name="modality"),
        rrb.StateTimelineView(origin=STAGES, name="stages"),
    ]
    hidden = {f"{robot}/collision_geometries": rrb.EntityBehavior(visible=False)}
    left = [rrb.Spatial3DView(origin=WORLD, name="cell", eye_controls=EYE, overrides=hidden)]
    if executed:
        left.append(
            rrb.Horizontal(
                rrb.Spatial2DView(origin=CAMERA, name="camera"),
                rrb.Spatial2DView(origin=REFERENCE, name="reference view"),
            )
        )
    left.append(rrb.TextLogView(origin="log", name="stages and candidates"))
    return rrb.Blueprint(
        rrb.Horizontal(rrb.Vertical(*left, row_shares=_shares(len(left))), rrb.Vertical(*plots)),
        rrb.TimePanel(timeline="time"),
        collapse_panels=False,
    )


def _shares(count: int) -> list[float]:
    """The 3D view gets the most room, the rest share what is left."""
    return [3.0] + [1.0] * (count - 1)
