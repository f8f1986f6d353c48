"""Poses in YAML: rpy follows the URDF convention, quaternions are scalar-first and unit."""

import numpy as np
import pytest
from pydantic import ValidationError

from runner.config.types import Pose


def test_rpy_is_rz_ry_rx_like_urdf():
    yaw = Pose(xyz=[1, 2, 3], rpy=[0, 0, np.pi / 2]).matrix()
    assert np.allclose(yaw[:3, :3] @ [1, 0, 0], [0, 1, 0])
    assert np.allclose(yaw[:3, 3], [1, 2, 3])


def test_quaternion_and_rpy_give_the_same_rotation():
    rpy = Pose(xyz=[0, 0, 0], rpy=[0.3, -0.2, 1.1]).rotation()
    from scipy.spatial.transform import Rotation

    x, y, z, w = Rotation.from_matrix(rpy).as_quat()
    assert np.allclose(Pose(xyz=[0, 0, 0], quat=[w, x, y, z]).rotation(), rpy)


def test_rotations_are_orthonormal():
    R = Pose(xyz=[0, 0, 0], quat=[0.7071, 0.0, 0.7071, 0.0]).rotation()
    assert np.allclose(R.T @ R, np.eye(3)) and np.isclose(np.linalg.det(R), 1.0)


@pytest.mark.parametrize(
    "bad",
    [
        {"xyz": [0, 0]},
        {"xyz": [0, 0, 0], "quat": [2, 0, 0, 0]},
        {"xyz": [0, 0, 0], "rpy": [0, 0, 0], "quat": [1, 0, 0, 0]},
        {"xyz": [0, 0, float("nan")]},
    ],
)
def test_invalid_poses_are_rejected(bad):
    with pytest.raises(ValidationError):
        Pose.model_validate(bad)
