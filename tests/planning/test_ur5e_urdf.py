"""The UR5e-like arm of cells/urdf/ur5e_wsg50.urdf against Universal Robots' published data."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

CELLS = Path(__file__).resolve().parents[2] / "cells" / "urdf"
UR5E = CELLS / "ur5e_wsg50.urdf"
IIWA = CELLS / "iiwa7_wsg50.urdf"
JOINTS = (
    "shoulder_pan_joint",
    "shoulder_lift_joint",
    "elbow_joint",
    "wrist_1_joint",
    "wrist_2_joint",
    "wrist_3_joint",
)
# Universal Robots' standard DH parameters of the UR5e: d [m], a [m], alpha [rad].
DH_D = (0.1625, 0.0, 0.0, 0.1333, 0.0997, 0.0996)
DH_A = (0.0, -0.425, -0.3922, 0.0, 0.0, 0.0)
DH_ALPHA = (np.pi / 2, 0.0, 0.0, np.pi / 2, -np.pi / 2, 0.0)
HAND_FRAMES = (
    "wsg_palm",
    "wsg_finger_left",
    "wsg_finger_right",
    "wsg_fingertip_left",
    "wsg_fingertip_right",
    "grasp_frame",
    "camera_link",
    "camera_optical_frame",
)


def dh_flange(theta: np.ndarray) -> np.ndarray:
    """T_base_flange (4, 4) of the standard DH chain Rz(theta) Tz(d) Tx(a) Rx(alpha)."""
    T = np.eye(4)
    for th, d, a, al in zip(theta, DH_D, DH_A, DH_ALPHA):
        ct, st, ca, sa = np.cos(th), np.sin(th), np.cos(al), np.sin(al)
        T = T @ np.array(
            [
                [ct, -st * ca, st * sa, a * ct],
                [st, ct * ca, -ct * sa, a * st],
                [0.0, sa, ca, d],
                [0.0, 0.0, 0.0, 1.0],
            ]
        )
    return T


@pytest.fixture(scope="module")
def model() -> pin.Model:
    return pin.buildModelFromUrdf(str(UR5E))


def frame_pose(model: pin.Model, q: np.ndarray, frame: str) -> np.ndarray:
    """T_base_frame (4, 4) at q."""
    data = model.createData()
    pin.framesForwardKinematics(model, data, q)
    return data.oMf[model.getFrameId(frame)].homogeneous


def arm_q(model: pin.Model, theta: np.ndarray) -> np.ndarray:
    """Model q with the six arm joints at theta [rad], the fingers closed."""
    q = pin.neutral(model)
    for name, value in zip(JOINTS, theta):
        q[model.joints[model.getJointId(name)].idx_q] = value
    return q


def test_the_arm_is_six_revolute_joints_in_chain_order(model):
    arm = [name for name in model.names[1:] if not name.startswith("wsg_")]
    assert arm == list(JOINTS)
    assert all(model.joints[model.getJointId(n)].shortname() == "JointModelRZ" for n in JOINTS)


def test_urdf_forward_kinematics_equals_the_dh_chain_at_random_configurations(model):
    rng = np.random.default_rng(11)
    for _ in range(50):
        theta = rng.uniform(-np.pi, np.pi, 6)
        T_urdf = frame_pose(model, arm_q(model, theta), "flange")
        assert np.allclose(T_urdf, dh_flange(theta), atol=1e-8), theta


def test_zero_pose_is_the_arm_stretched_along_minus_x(model):
    flange = frame_pose(model, arm_q(model, np.zeros(6)), "flange")[:3, 3]
    assert np.allclose(flange, [-0.425 - 0.3922, -0.1333 - 0.0996, 0.1625 - 0.0997], atol=1e-9)


def test_limits_are_the_data_sheet_s_with_the_elbow_at_half_a_turn(model):
    ids = [model.joints[model.getJointId(n)].idx_q for n in JOINTS]
    upper = model.upperPositionLimit[ids]
    assert np.allclose(upper, [2 * np.pi, 2 * np.pi, np.pi, 2 * np.pi, 2 * np.pi, 2 * np.pi])
    assert np.allclose(model.lowerPositionLimit[ids], -upper)
    assert np.allclose(model.velocityLimit[ids], np.radians(180.0))


def test_hand_and_camera_sit_on_the_flange_as_on_the_iiwa(model):
    iiwa = pin.buildModelFromUrdf(str(IIWA))
    T_ur_flange = frame_pose(model, pin.neutral(model), "flange")
    T_iiwa_flange = frame_pose(iiwa, pin.neutral(iiwa), "iiwa_link_ee")
    for frame in HAND_FRAMES:
        mine = np.linalg.solve(T_ur_flange, frame_pose(model, pin.neutral(model), frame))
        theirs = np.linalg.solve(T_iiwa_flange, frame_pose(iiwa, pin.neutral(iiwa), frame))
        assert np.allclose(mine, theirs, atol=1e-9), frame


def test_collision_bodies_are_primitives_on_every_arm_link(model):
    geom = pin.buildGeomFromUrdf(model, str(UR5E), pin.COLLISION)
    kinds = {type(g.geometry).__name__ for g in geom.geometryObjects}
    assert kinds <= {"Cylinder", "Box"}
    carried = {model.names[g.parentJoint] for g in geom.geometryObjects}
    assert set(JOINTS) <= carried


def test_the_urdf_is_what_its_generator_writes():
    import runpy
    import sys

    sys.path.insert(0, str(CELLS))
    try:
        generator = runpy.run_path(str(CELLS / "generate_ur5e_wsg50.py"), run_name="check")
    finally:
        sys.path.remove(str(CELLS))
    assert generator["urdf"]() == UR5E.read_text()
