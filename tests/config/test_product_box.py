"""Boxes where products stand: how far two of them interpenetrate, along any orientation."""

from __future__ import annotations

import numpy as np
import pytest

from runner.config.fixture import Box
from runner.config.product_box import overlap_depth


def box(x: float, y: float, z: float, size: tuple[float, float, float], yaw: float = 0.0) -> Box:
    T = np.eye(4)
    T[:2, :2] = [[np.cos(yaw), -np.sin(yaw)], [np.sin(yaw), np.cos(yaw)]]
    T[:3, 3] = (x, y, z)
    return Box("b", T, np.array(size, float))


def test_overlap_is_the_least_penetration_and_negative_when_apart():
    board = box(0.0, 0.0, 0.0, (1.0, 1.0, 0.02))
    assert overlap_depth(board, box(0.0, 0.0, 0.05, (0.1, 0.1, 0.1))) == pytest.approx(0.01)
    assert overlap_depth(board, box(0.0, 0.0, 0.06, (0.1, 0.1, 0.1))) == pytest.approx(0.0)
    assert overlap_depth(board, box(0.0, 0.0, 0.08, (0.1, 0.1, 0.1))) == pytest.approx(-0.02)


def test_a_turned_box_is_apart_where_its_bounding_box_would_overlap():
    a = box(0.0, 0.0, 0.0, (0.1, 0.1, 0.1))
    turned = box(0.115, 0.115, 0.0, (0.1, 0.1, 0.1), yaw=np.pi / 4)  # corner towards a's corner
    assert overlap_depth(a, turned) < 0
    assert overlap_depth(a, box(0.09, 0.0, 0.0, (0.1, 0.1, 0.1), yaw=np.pi / 4)) > 0
