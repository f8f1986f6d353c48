"""run.rrd and series.npz of the README's run (the shared `shipped_run`), read back with rerun's
own reader: the blueprint, the URDF tree, the camera, the pads' forces, the named series."""

from __future__ import annotations

import numpy as np
import pytest

from runner.execution.run_recording import arm_frame_poses
from runner.execution.run_series import SERIES_FILE, read_series
from runner.robot import PIVOT_SPEED
from tests.recording_reader import ReadRecording
from tests.shipped import shipped_cell, shipped_robot


@pytest.fixture(scope="module")
def recording(shipped_run) -> ReadRecording:
    assert shipped_run.exit_code == 0, shipped_run.output
    return ReadRecording(shipped_run.folder / "run.rrd")


def test_the_recording_ships_a_blueprint_with_the_cell_the_camera_and_the_plots(recording):
    views = recording.views()
    assert views["world"] == "3D" and views["world/camera/image"] == "2D"
    assert views["reference"] == "2D"
    for plot in ("series/force", "series/slip", "series/pivot", "series/modality"):
        assert views[plot] == "TimeSeries", plot
    assert views["log/stages"] == "StateTimeline"


def test_the_robot_is_its_urdf_tree_with_named_frames_animated_per_joint(recording):
    cell = shipped_cell().robot
    frames = {row[0] for row in recording.column("/tf_static", "Transform3D:child_frame")}
    assert {*cell.pad_links, cell.camera_frame, cell.grasp_frame} <= frames
    for joint in cell.arm_joints:
        rows = recording.column(f"/world/robot/joints/{joint}", "Transform3D:child_frame")
        assert len(rows) > 100, joint  # one per logged sample, not one static pose
    visuals = [e for e in recording.entities() if "/visual_geometries/" in e]
    assert any(cell.pad_links[0] in e for e in visuals)


def test_the_camera_is_a_pinhole_with_rgb_and_depth_and_the_reference_view(recording):
    pinholes = recording.column("/world/camera/image", "Pinhole:image_from_camera")
    assert len(pinholes) >= 4  # one per snapshot (before and after each snapshot stage)
    assert recording.column("/world/camera/image/rgb", "EncodedImage:blob")
    assert recording.column("/world/camera/image/depth", "DepthImage:buffer")
    assert recording.column("/world/camera", "Transform3D:translation")
    assert len(recording.column("/reference", "EncodedImage:blob")) == 4  # one per job


def test_the_servos_matched_keypoints_are_drawn_on_the_frames_they_were_matched_in(recording):
    points = recording.column("/world/camera/image/keypoints", "Points2D:positions")
    matched = [row for row in points if row]
    assert len(matched) >= 4  # every job servos (4.3.1), a frame kept every half second
    k = shipped_cell().camera
    for row in matched:
        xy = np.array(row)
        assert len(xy) >= 8  # the servo's fewest matches (PointServoSettings.min_keypoints)
        assert (
            (xy >= 0).all() and (xy[:, 0] < k.width / 2).all() and (xy[:, 1] < k.height / 2).all()
        )


def test_the_pads_forces_are_arrows_at_the_pad_frames(recording):
    for finger in ("left", "right"):
        vectors = recording.column(f"/world/tactile/{finger}", "Arrows3D:vectors")
        lengths = np.linalg.norm(np.array([row[0] for row in vectors]), axis=1)
        assert len(vectors) > 50 and lengths.max() > 0.005, finger  # > 0.5 N at 1 cm/N


def test_the_series_are_named_with_units_and_the_pivot_angle_is_one(recording):
    for entity in ("force/f_n", "force/f_nLS", "force/f_nP", "slip/omega_hat", "slip/c_tilde"):
        name = recording.column(f"/series/{entity}", "SeriesLines:names")[0][0]
        assert "[" in name and "]" in name, (entity, name)
    planned = recording.scalars("/series/pivot/planned")
    measured = recording.scalars("/series/pivot/measured")
    assert np.nanmax(np.abs(planned)) > 0.2  # the shipped task pivots P_A (4.4.1)
    assert np.nanmax(np.abs(measured)) > 0.1
    assert "[rad]" in recording.column("/series/pivot/measured", "SeriesLines:names")[0][0]


def test_stage_spans_and_rejected_candidates_are_text_and_state_timelines(recording):
    states = {row[0] for row in recording.column("/log/stages", "StateChange:state") if row}
    assert any(s.endswith(": release") for s in states), states
    texts = recording.column("/log/stages", "TextLog:text")
    assert any(row[0].endswith("started") for row in texts)


def test_the_run_writes_the_series_file_its_figures_need(shipped_run):
    series = read_series(shipped_run.folder / SERIES_FILE)
    assert len(series) == 4
    pivoting = [s for s in series.values() if (s.modality == 1).any()]
    assert pivoting, "no job of the shipped task pivoted"
    s = pivoting[0]
    assert np.all(np.isfinite(s.static_force(1)[s.modality == 1]))
    assert np.nanmax(np.abs(s.pivot_speed())) <= 1.5 * PIVOT_SPEED  # no spike at the reset


def test_the_frames_of_one_forward_kinematics_are_each_frames_own_pose() -> None:
    """arm_frame_poses reads every frame off one forward kinematics per configuration: the very
    matrices frame_pose computes frame by frame."""
    robot = shipped_robot()
    rng = np.random.default_rng(3)
    q = rng.uniform(robot.lower, robot.upper, (6, len(robot.lower)))
    frames = (robot.grasp_frame, robot.spec.camera_frame)
    poses = arm_frame_poses(robot, q, frames)
    for frame, kept in zip(frames, poses):
        want = [robot.frame_pose(robot.full_q(qi), frame) for qi in q]
        assert all(np.array_equal(a, b) for a, b in zip(kept, want))
