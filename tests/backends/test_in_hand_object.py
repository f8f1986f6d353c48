"""The held object: holds, pivots, drops; loaded by gravity and by the grasp frame's motion."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import quad

from runner.backends.sim.contact_patch import PadParams, xi_k
from runner.backends.sim.in_hand_object import (
    FORCE_TOO_LOW,
    FrameMotion,
    InHandObject,
    static_frame,
)
from runner.backends.sim.object_truth import ObjectTruth
from tests.backends.conftest import R_WORLD_GRASP_VERTICAL_PLANE as R_VERTICAL

DT = 1e-3


def hold(block, f_n: float, seconds: float, motion: FrameMotion | None = None) -> InHandObject:
    obj = InHandObject(block, PadParams(), DT)
    obj.set_normal_forces((f_n, f_n))
    motion = motion or static_frame(R_VERTICAL)
    for _ in range(round(seconds / DT)):
        obj.step(motion)
    return obj


def test_a_firm_grasp_holds_the_object_still(block) -> None:
    """Inside the LS nothing slides: only the elastic twist of the bristles remains."""
    obj = hold(block, 9.0, 1.0)
    assert abs(obj.theta) < 2e-3
    assert abs(obj.twist().omega) < 1e-6
    assert obj.held


def test_the_pads_carry_the_gravity_wrench_when_holding(block) -> None:
    """Static equilibrium: pad friction sums to m g up and to the gravity torque about the pad centre."""
    obj = hold(block, 9.0, 0.5)
    total = obj.pad_wrenches().sum(0)
    m, g = block.mass, 9.81
    assert abs(total[1] - m * g) < 1e-3
    assert abs(total[2] - m * g * obj.c[0]) < 1e-4


def test_a_lower_grasp_force_lets_the_object_pivot_towards_vertical(block) -> None:
    """Below the torsional limit the object rotates under gravity and stops as its torque shrinks."""
    obj = hold(block, 4.0, 2.0)
    assert obj.theta < -0.3  # CoM at +x swings down (negative rotation about z_G)
    assert abs(obj.twist().omega) < 1e-3  # it came to rest
    assert np.hypot(obj.pose().x, obj.pose().y) < 5e-3  # mostly rotation, little translation
    assert obj.held


def test_too_little_force_drops_the_object_and_says_why(block) -> None:
    """2 mu f_n < m g: the object slides off the pads; the drop has a time and a cause."""
    obj = hold(block, 0.2, 3.0)
    assert not obj.held
    assert obj.drop.cause == FORCE_TOO_LOW
    assert 0.0 < obj.drop.time < 3.0
    assert obj.drop.load > block.mu * obj.drop.f_n  # capacity mu (f_n1 + f_n2) below the load


def test_gravity_along_the_grasp_axis_loads_nothing_in_the_pad_plane(block) -> None:
    """With the pad plane horizontal the same low force holds: the tilt of the grasp plane sets the load."""
    obj = hold(block, 1.0, 1.0, static_frame(np.eye(3)))  # z_G vertical
    assert abs(obj.theta) < 1e-6 and obj.held


def test_accelerating_the_hand_upwards_adds_to_the_load(block) -> None:
    """A grasp that holds at rest pivots when the arm accelerates the object upwards at 1 g."""
    at_rest = hold(block, 7.0, 0.5)
    lifted = hold(
        block, 7.0, 0.5, FrameMotion(R_VERTICAL, np.array([0, 0, 9.81]), np.zeros(3), np.zeros(3))
    )
    assert abs(at_rest.theta) < 5e-3
    assert lifted.theta < -0.05


def test_smaller_steps_give_the_same_pivot(block) -> None:
    """The integration is converged at the default step: halving dt moves the final angle < 2%."""
    coarse = hold(block, 4.0, 1.0)
    fine = InHandObject(block, PadParams(), DT / 2)
    fine.set_normal_forces((4.0, 4.0))
    for _ in range(round(1.0 / (DT / 2))):
        fine.step(static_frame(R_VERTICAL))
    assert abs(coarse.theta - fine.theta) < 0.02 * abs(fine.theta)


def test_the_pad_wrench_read_out_is_the_sum_over_the_elements(block) -> None:
    """The sensors' fast read-out (from the step's linear system) equals the explicit element sum."""
    obj = hold(block, 4.0, 0.3)  # mid-pivot: sliding, viscous and elastic terms all present
    assert abs(obj.twist().omega) > 0.05
    assert np.allclose(obj.pad_wrenches(), obj.field.pad_wrenches(), rtol=1e-6, atol=1e-9)


def turn_gripper(block, f_n: float) -> InHandObject:
    """Turn the grasp frame by 1 rad about the grasp axis (1 rad/s) holding the CoM 3 cm below the pads."""
    hanging = type(block)(
        mass=block.mass,
        inertia=block.inertia,
        com=(0.0, -0.03),
        mu=block.mu,
        beta_A=block.beta_A,
        face_min=(-0.08, -0.08),
        face_max=(0.08, 0.08),
    )
    obj = InHandObject(hanging, PadParams(), DT)
    obj.set_normal_forces((f_n, f_n))
    for k in range(round(1.5 / DT)):
        t = k * DT
        phi, phi_dot = min(max(t - 0.2, 0.0), 1.0), (1.0 if 0.2 <= t < 1.2 else 0.0)
        c, s = np.cos(phi), np.sin(phi)
        R = R_VERTICAL @ np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        obj.step(FrameMotion(R, np.zeros(3), np.array([0.0, 0.0, phi_dot]), np.zeros(3)))
    return obj


def test_gripper_pivoting_leaves_a_hanging_object_vertical(block) -> None:
    """Section 3.6.2: at a force that only prevents translation (2 mu f_n > m g) the fingers turn
    around the object, which keeps hanging: its world angle phi + theta stays near zero."""
    obj = turn_gripper(block, 1.2)
    assert obj.held
    assert abs(1.0 + obj.theta) < 0.2


def test_a_firm_grasp_turns_the_object_with_the_gripper(block) -> None:
    obj = turn_gripper(block, 9.0)
    assert abs(obj.theta) < 0.01


def test_break_away_comes_at_the_torsional_limit_after_elastic_presliding() -> None:
    """A slowly growing pure torque twists the bristles elastically, then breaks the contact
    away at 2 tau_nmax (2.28), two pads; no gravity in the pad plane (pad plane horizontal)."""
    pad, f_n, mu = PadParams(), 5.0, 0.6
    nu_k = quad(lambda r: r * r * (1 - r**pad.k) ** (1 / pad.k), 0, 1)[0]  # (2.27)
    tau_max = 2 * mu * xi_k(pad.k) * nu_k * pad.delta * f_n ** (pad.gamma + 1)  # (2.28)
    truth = ObjectTruth(mass=0.1, inertia=2e-4, com=(0.0, 0.0), mu=mu, beta_A=0.0)
    obj = InHandObject(truth, pad, DT)
    obj.set_normal_forces((f_n, f_n))
    rate = 0.02  # [N m/s]
    theta_at_80, tau_break = None, None
    for k in range(round(4 * tau_max / rate / DT)):
        tau = rate * k * DT
        obj.set_external_wrench((0.0, 0.0, tau))
        obj.step(static_frame(np.eye(3)))
        if theta_at_80 is None and tau >= 0.8 * 2 * tau_max:
            theta_at_80 = obj.theta
        if abs(obj.twist().omega) > 0.05:
            tau_break = tau
            break
    assert tau_break == pytest.approx(2 * tau_max, rel=0.05)
    assert 0.0 < theta_at_80 < 5e-3  # elastic twist only, before break-away
