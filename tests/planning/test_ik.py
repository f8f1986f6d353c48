"""IK (DLS) with the limit-margin task of a redundant arm: the pose is kept, the joints move off their limits."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from runner.planning import ik
from runner.planning.ik import (
    MARGIN_IK,
    FrameIK,
    IKSettings,
    _inverse,
    _random_seed,
    ik_solutions,
    joint_margin,
    limit_push,
    out_of_reach,
    solve_ik,
)
from runner.planning.reach import wrist_reach
from runner.robot import PIVOT_FRAME, Robot
from tests.shipped import shipped_robot

# A front grasp on the left of the tray as plain DLS found it: joint 5 is 0.06 rad off its limit.
NEAR_LIMIT = np.array([-0.29, 1.14, 0.23, -1.42, 2.91, 0.95, -0.07])


@pytest.fixture(scope="module")
def robot() -> Robot:
    return shipped_robot()


def test_the_push_is_zero_mid_range_and_points_away_from_a_near_limit() -> None:
    lower, upper = np.full(3, -2.0), np.full(3, 2.0)
    push = limit_push(np.array([0.0, 1.9, -1.8]), lower, upper, zone=0.5)
    assert push[0] == 0.0
    assert push[1] == pytest.approx(-0.4) and push[2] == pytest.approx(0.3)


def test_the_margin_names_the_joint_closest_to_a_limit(robot) -> None:
    m = joint_margin(NEAR_LIMIT, robot.lower, robot.upper)
    assert m.joint == 4 and m.margin == pytest.approx(robot.upper[4] - 2.91)


def test_the_limit_task_keeps_the_pose_and_moves_the_self_motion_off_the_limit(robot) -> None:
    arm = robot.index.arm
    T = robot.T_world_grasp(NEAR_LIMIT)
    seed = robot.full_q(NEAR_LIMIT)
    plain = solve_ik(robot, robot.grasp_frame, T, seed, arm)
    kept = solve_ik(robot, robot.grasp_frame, T, seed, arm, MARGIN_IK)
    assert plain is not None and kept is not None
    assert np.allclose(robot.T_world_grasp(kept[arm]), T, atol=1e-3)
    before = joint_margin(plain[arm], robot.lower, robot.upper).margin
    after = joint_margin(kept[arm], robot.lower, robot.upper).margin
    assert before < 0.07 and after > before + 0.1


def test_six_active_joints_have_no_self_motion_so_the_limit_task_stays_off(robot) -> None:
    active = robot.index.arm[:6]
    q = robot.full_q(NEAR_LIMIT)
    T = robot.frame_pose(q, "iiwa_link_6")
    settings = IKSettings(limit_zone=0.5, limit_gain=0.5)
    a = solve_ik(robot, "iiwa_link_6", T, q, active)
    b = solve_ik(robot, "iiwa_link_6", T, q, active, settings)
    assert a is not None and b is not None and np.allclose(a, b)


def _beyond(robot: Robot, rng: np.random.Generator) -> np.ndarray:
    """A random grasp-frame pose whose wrist centre is 1-5 cm past the arm's reach."""
    reach = wrist_reach(robot)
    T = robot.T_world_grasp(rng.uniform(robot.lower, robot.upper))
    w = T[:3, :3] @ reach.w_grasp + T[:3, 3] - reach.centre
    T[:3, 3] += w / np.linalg.norm(w) * (reach.radius - np.linalg.norm(w) + rng.uniform(0.01, 0.05))
    return T


def test_a_pose_past_the_wrist_reach_is_rejected_and_full_restarts_find_nothing_either(robot):
    rng = np.random.default_rng(8)
    q0, arm = robot.full_q(np.zeros(7)), robot.index.arm
    for _ in range(3):
        T = _beyond(robot, rng)
        assert out_of_reach(robot, robot.grasp_frame, T, q0, arm)
        futile = [
            solve_ik(robot, robot.grasp_frame, T, robot.full_q(a), arm)
            for a in rng.uniform(robot.lower, robot.upper, (40, 7))
        ]
        assert all(q is None for q in futile)


def test_a_reachable_pose_is_never_rejected(robot):
    rng = np.random.default_rng(9)
    for _ in range(200):
        q = robot.full_q(rng.uniform(robot.lower, robot.upper), rng.uniform(-np.pi, np.pi))
        for frame in (robot.grasp_frame, PIVOT_FRAME):
            T = robot.frame_pose(q, frame)
            assert not out_of_reach(robot, frame, T, q, robot.index.arm)
            assert not out_of_reach(robot, frame, T, q, np.r_[robot.index.arm, robot.index.pivot])


def test_a_rejected_pose_leaves_the_generator_where_the_futile_restarts_would(robot):
    T, arm = _beyond(robot, np.random.default_rng(10)), robot.index.arm
    q0 = robot.full_q(np.zeros(7))
    settings = IKSettings(restarts=6)
    fast, slow = np.random.default_rng(11), np.random.default_rng(11)
    assert ik_solutions(robot, robot.grasp_frame, T, q0, arm, fast, settings) == []
    for attempt in range(1, settings.restarts):  # what the restarts without the reject do
        seed = _random_seed(robot, q0, arm, slow, attempt)
        assert solve_ik(robot, robot.grasp_frame, T, seed, arm, settings) is None
    assert fast.random() == slow.random()


def _solves(robot: Robot, settings: IKSettings) -> list[np.ndarray | None]:
    """Restarts from uniform seeds towards reachable grasp-frame poses: many end in local minima."""
    rng, arm = np.random.default_rng(12), robot.index.arm
    out = []
    for _ in range(40):
        T = robot.T_world_grasp(rng.uniform(robot.lower, robot.upper))
        seed = robot.full_q(rng.uniform(robot.lower, robot.upper))
        out.append(solve_ik(robot, robot.grasp_frame, T, seed, arm, settings))
    return out


@pytest.mark.parametrize("settings", [IKSettings(), MARGIN_IK], ids=["plain", "limit_task"])
def test_a_stalled_solve_ends_as_all_its_iterations_would(robot, settings, monkeypatch) -> None:
    stopping = _solves(robot, settings)
    monkeypatch.setattr(ik, "STALL_STEP", -1.0)  # never stalled: every iteration runs
    running = _solves(robot, settings)
    assert 5 <= sum(q is None for q in running) <= 35  # both outcomes are exercised
    for a, b in zip(stopping, running):
        assert (a is None and b is None) or (
            a is not None and b is not None and np.array_equal(a, b)
        )


def test_the_step_inverts_exactly_as_numpy_does() -> None:
    rng = np.random.default_rng(13)
    for _ in range(100):
        J = rng.normal(size=(6, 7))
        A = J @ J.T + 1e-4 * np.eye(6)
        assert np.array_equal(_inverse(A), np.linalg.inv(A))


def _reference_step(robot: Robot, q: np.ndarray, p: ik._Problem, settings: IKSettings):
    """The DLS step as it was before its speed-up (fancy-indexed copies, −J formed), verbatim."""
    model, data, active = robot.augmented, robot.data, np.arange(robot.augmented.nq)[p.active]
    pin.framesForwardKinematics(model, data, q)
    iMd = data.oMf[p.frame_id].actInv(p.target)
    err = pin.log6(iMd).vector
    J = pin.computeFrameJacobian(model, data, q, p.frame_id, pin.LOCAL)[:, active]
    J = -pin.Jlog6(iMd.inverse()) @ J
    J_pinv = J.T @ _inverse(J @ J.T + p.damping)
    dq = -J_pinv @ err
    pushing = False
    if p.limit_task:
        push = settings.limit_gain * limit_push(q[active], p.lower, p.upper, settings.limit_zone)
        dq += push - J_pinv @ (J @ push)
        pushing = bool(np.abs(push).max(initial=0.0) > 1e-4)
    q_next = q.copy()
    q_next[active] = np.minimum(np.maximum(q[active] + dq, p.lower), p.upper)
    moved = float(np.abs(q_next[active] - q[active]).max())
    return q_next, math.sqrt(err.dot(err)), pushing, moved


@pytest.mark.parametrize("settings", [IKSettings(), MARGIN_IK], ids=["plain", "limit_task"])
@pytest.mark.parametrize("frame", ["grasp", "pivot"])
def test_the_step_is_the_reference_step_bit_for_bit(robot, settings, frame) -> None:
    rng, arm = np.random.default_rng(14), robot.index.arm
    name, active = (
        (robot.grasp_frame, arm)
        if frame == "grasp"
        else (PIVOT_FRAME, np.r_[arm, robot.index.pivot])
    )
    zone, outside = settings.limit_zone, 0  # steps with every joint outside the limit zone
    for _ in range(30):
        target = robot.frame_pose(robot.full_q(rng.uniform(robot.lower, robot.upper), 0.3), name)
        p = ik._problem(robot, name, target, active, settings)
        q = robot.full_q(rng.uniform(robot.lower, robot.upper), rng.uniform(-1.0, 1.0))
        for _ in range(40):  # along the reference's own iterates: far, near and on the pose
            want = _reference_step(robot, q, p, settings)
            got = ik._step(robot, q, p)
            assert got.q.tobytes() == want[0].tobytes() and tuple(got)[1:] == want[1:]
            outside += joint_margin(q[active], p.lower, p.upper).margin >= zone
            q = want[0]
    assert zone == 0.0 or 20 < outside < 1180, outside  # both branches of the limit task exercised


def test_the_restarts_solve_as_solve_ik_does_from_the_same_seeds(robot) -> None:
    rng, arm = np.random.default_rng(15), robot.index.arm
    settings = IKSettings(restarts=8, solutions=8, min_distance=0.0)
    for _ in range(5):
        q0 = robot.full_q(rng.uniform(robot.lower, robot.upper))
        T = robot.T_world_grasp(rng.uniform(robot.lower, robot.upper))
        state = rng.bit_generator.state
        found = ik_solutions(robot, robot.grasp_frame, T, q0, arm, rng, settings)
        again = np.random.default_rng()
        again.bit_generator.state = state
        seeds = [q0] + [_random_seed(robot, q0, arm, again, a) for a in range(1, 8)]
        each = [solve_ik(robot, robot.grasp_frame, T, s, arm, settings) for s in seeds]
        each = sorted((q for q in each if q is not None), key=lambda q: np.linalg.norm(q - q0))
        assert len(found) == len(each) > 0
        assert all(np.array_equal(a, b) for a, b in zip(found, each))


@pytest.mark.parametrize("settings", [IKSettings(), MARGIN_IK])
def test_a_frame_ik_solves_each_target_as_solve_ik_does(robot, settings) -> None:
    """FrameIK builds the shared part of the problem once: the same solutions, bit for bit,
    and the same None for a pose out of reach."""
    rng, arm = np.random.default_rng(16), robot.index.arm
    solver = FrameIK(robot, robot.grasp_frame, arm, settings)
    far = np.eye(4)
    far[:3, 3] = 10.0
    targets = [robot.T_world_grasp(rng.uniform(robot.lower, robot.upper)) for _ in range(8)]
    for T in [*targets, far]:
        seed = robot.full_q(rng.uniform(robot.lower, robot.upper))
        want = solve_ik(robot, robot.grasp_frame, T, seed, arm, settings)
        got = solver.solve(T, seed)
        assert (got is None) == (want is None)
        assert got is None or np.array_equal(got, want)
