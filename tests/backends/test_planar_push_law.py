"""Quasi-static pushing on the ellipsoidal limit surface (Lynch, Maekawa & Tanie 1992), the plant's law."""

from __future__ import annotations

import numpy as np
import pytest

from runner.backends.sim.planar_push_law import (
    GRAVITY,
    contact_velocity,
    limit_surface_length,
    push_force,
    pushed_twist,
    sticking_twist,
    tips,
)

C = limit_surface_length((0.06, 0.075))  # P_B's footprint


def test_the_limit_surface_length_of_a_square_is_its_mean_distance_from_the_centre() -> None:
    """For a unit square, E|r| = (sqrt 2 + ln(1 + sqrt 2)) / 6."""
    assert limit_surface_length((1.0, 1.0), samples=200) == pytest.approx(
        (np.sqrt(2) + np.log(1 + np.sqrt(2))) / 6, rel=1e-4
    )


def test_a_push_through_the_centre_of_mass_translates_the_box_by_the_pusher_displacement() -> None:
    twist = pushed_twist(np.array([0.03, 0.0]), np.array([-1.0, 0.0]), np.array([-0.002, 0.0]), C)
    np.testing.assert_allclose(twist.translation, [-0.002, 0.0], atol=1e-12)
    assert twist.rotation == pytest.approx(0.0, abs=1e-12)


def test_an_off_centre_push_turns_the_box_away_and_its_contact_point_follows_the_pusher() -> None:
    r, d = np.array([0.03, 0.01]), np.array([-0.002, 0.0])
    twist = pushed_twist(r, np.array([-1.0, 0.0]), d, C)
    assert (
        twist.rotation > 0.0
    )  # pushed at +y on its +x face towards -x: it turns counter-clockwise
    assert np.linalg.norm(twist.translation) < np.linalg.norm(d)
    np.testing.assert_allclose(
        contact_velocity(twist, r), d, atol=1e-12
    )  # sticking: inside the motion cone


def test_a_push_outside_the_motion_cone_slides_along_the_face() -> None:
    """A pusher moving mostly along the face slides on it: the contact's normal motion still matches the
    pusher's, its tangential motion does not."""
    r, n, d = np.array([0.03, 0.0]), np.array([-1.0, 0.0]), np.array([-0.001, 0.004])
    twist = pushed_twist(r, n, d, C, mu_contact=0.3)
    v = contact_velocity(twist, r)
    assert v @ n == pytest.approx(d @ n)
    assert abs(v[1]) < abs(d[1])
    sticking = sticking_twist(r, d, C)
    assert not np.allclose(twist.translation, sticking.translation)


def test_p_b_pushed_at_its_grasp_height_tips_and_low_it_slides() -> None:
    """mu_b m g at 0.1425 m beats the CoM's 3 cm lever over the far edge; at 5 cm it does not."""
    m = 0.25
    f = push_force(m, 0.3)
    assert f == pytest.approx(0.3 * m * GRAVITY)
    assert tips(f, 0.1425, 0.03, 0.06, m)
    assert not tips(f, 0.05, 0.03, 0.06, m)
