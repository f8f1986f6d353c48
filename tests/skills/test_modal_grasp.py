"""The grasp controller behind the runner's GraspController protocol, closed on the simulator."""

from __future__ import annotations

import numpy as np
import pytest

from runner.api.observations import FINGERS, FingerWrench, pad_wrench_on_object
from runner.backends.sim.sim_backend import SimBackend
from runner.execution.grasp_controller import GraspController
from runner.planning.segment import PIVOTING, SLIPPING_AVOIDANCE
from skills.contact import LimitSurface, combine_fingers
from skills.modal_grasp import GraspControlConfig, ModalGraspController, grasp_measurement

SAMPLE = 1.0 / 500.0


@pytest.fixture(scope="module")
def limit_surface(standing) -> LimitSurface:
    return LimitSurface(standing[0].cell.pad.k)


def _held(standing, limit_surface, f_n: float = 6.0):
    """P_B grasped with f_n [N] at the end of its planned lift (R3): upright, hanging from the grasp."""
    loaded, plan = standing
    cell, product = loaded.cell, loaded.products["P_B"]
    lift = next(r for r in plan.jobs[0].chosen.requests if r.name == "R3")
    backend = SimBackend.from_cell(cell, seed=2, q0=lift.segments[-1].q_end)
    backend.attach_object(product, product.grasp("front").pose.matrix(), f_n=f_n)
    config = GraspControlConfig.from_configs(product, cell, 1.1, 10.0, 7.0, 250.0)
    return backend, ModalGraspController(config, backend.T_grasp_finger, limit_surface), product


def _run(backend, controller, seconds: float) -> list:
    states = []
    for _ in range(round(seconds / SAMPLE)):
        backend.advance(SAMPLE)
        backend.command_grasp_force(
            controller.step(SAMPLE, backend.finger_wrench("left"), backend.finger_wrench("right"))
        )
        states.append(controller.state)
    return states


def test_it_is_the_runners_grasp_controller(standing, limit_surface) -> None:
    assert isinstance(_held(standing, limit_surface)[1], GraspController)


def test_slipping_avoidance_lowers_the_force_yet_keeps_the_product_still(
    standing, limit_surface
) -> None:
    """(3.50): from the 6 N it was grasped with, the force comes down towards k_s f_nLS while the
    product neither drops nor turns in the fingers (the plant's own angle says so)."""
    backend, controller, _ = _held(standing, limit_surface)
    states = _run(backend, controller, 1.5)
    assert all(s.modality == SLIPPING_AVOIDANCE for s in states)
    assert states[-1].f_n < 5.0
    assert not [e for e in backend.events() if e.kind == "drop"]
    assert abs(backend.sim.object.theta) < 0.05


def test_the_pivoting_modality_decays_the_force_to_k_s_f_t_over_mu(standing, limit_surface) -> None:
    """(3.54): f_nP = k_s f_t / mu of one finger's share, bounded below by the cell's minimum force."""
    backend, controller, product = _held(standing, limit_surface)
    _run(backend, controller, 0.5)
    controller.set_modality(PIVOTING, "gripper_pivot")
    states = _run(backend, controller, 3.0)
    f_t_share = 0.5 * np.mean([s.f_t for s in states[-50:]])
    expected = max(1.1 * f_t_share / product.mu, standing[0].cell.gripper.min_force)
    assert states[-1].modality == PIVOTING and controller.ready()
    assert states[-1].f_n == pytest.approx(expected, rel=0.1)
    controller.set_modality(SLIPPING_AVOIDANCE)
    assert _run(backend, controller, 0.1)[-1].modality == SLIPPING_AVOIDANCE


def test_a_gripper_pivot_is_ready_once_the_pads_measure_f_nP(standing, limit_surface) -> None:
    """3.6.2: the command is f_nP at once; the arm may turn once the gripper's force loop got there."""
    backend, controller, _ = _held(standing, limit_surface)
    _run(backend, controller, 0.2)
    controller.set_modality(PIVOTING, "gripper_pivot")
    first = _run(backend, controller, SAMPLE)[-1]
    assert backend.gripper_state().force > first.f_n + 1.0 and not controller.ready()
    _run(backend, controller, 0.5)
    assert controller.ready()


def test_an_object_pivot_ends_itself_once_the_force_reaches_f_nP(standing, limit_surface) -> None:
    """3.6.1: slipping avoidance returns when the decay reaches f_nP, even if the plan's hold says 0 first."""
    backend, controller, _ = _held(standing, limit_surface)
    _run(backend, controller, 0.2)
    controller.set_modality(PIVOTING, "vertical_object_pivot")
    _run(backend, controller, 0.1)
    controller.set_modality(SLIPPING_AVOIDANCE)
    states = _run(backend, controller, 3.0)
    running = [s.modality for s in states]
    assert (
        running[0] == PIVOTING and states[0].f_n > states[running.index(SLIPPING_AVOIDANCE) - 1].f_n
    )
    assert running[-1] == SLIPPING_AVOIDANCE and controller.ready()


def test_a_gripper_pivot_holds_f_nP_as_the_pads_measure_it_past_the_gripper_dead_band(
    standing, limit_surface
) -> None:
    """3.6.2 at f_nP: the gripper's loop ignores force errors under its dead band (appendix C,
    0.5 N), and stepping down from the slipping-avoidance force it overshoots into it; the
    controller's outer loop brings what the pads measure to f_nP all the same."""
    backend, controller, _ = _held(standing, limit_surface, f_n=9.0)
    _run(backend, controller, 0.02)
    controller.set_modality(PIVOTING, "gripper_pivot")
    _run(backend, controller, 1.0)
    measured, targets = [], []
    for _ in range(500):
        targets.append(_run(backend, controller, SAMPLE)[-1].f_n)
        measured.append(backend.gripper_state().force)
    assert np.mean(measured) == pytest.approx(np.mean(targets), abs=0.1)


def test_a_gripper_pivot_switched_back_holds_f_nP_until_the_object_stops_turning(
    standing, limit_surface
) -> None:
    """The 4.1 switch back keeps f_nP while omega-hat says the object still turns in the fingers
    (not ready meanwhile), then slipping avoidance takes over within the settling's bound."""
    backend, controller, _ = _held(standing, limit_surface)
    _run(backend, controller, 0.2)
    controller.set_modality(PIVOTING, "gripper_pivot")
    f_nP = _run(backend, controller, 1.0)[-1].f_n
    controller.set_modality(SLIPPING_AVOIDANCE)
    controller.settling.begin(0.3)  # as if the object still turned at 0.3 rad/s at the switch
    first = _run(backend, controller, SAMPLE)[-1]
    assert first.modality == PIVOTING and first.f_n == pytest.approx(f_nP, rel=0.1)
    assert not controller.ready()
    states = _run(backend, controller, controller.config.settling.longest + 0.05)
    assert states[-1].modality == SLIPPING_AVOIDANCE and controller.ready()


def test_its_grasp_measurement_is_the_apis_pad_wrenches_combined_bit_for_bit(standing) -> None:
    """The float path of grasp_measurement gives exactly what pad_wrench_on_object and
    combine_fingers give, on the simulator's own finger frames at several openings."""
    rng = np.random.default_rng(0)
    backend = SimBackend.from_cell(standing[0].cell, seed=0)
    for width in (0.0, 0.031, 0.0625, 0.08):
        backend.sim.gripper.width = width
        for _ in range(50):
            left, right = (
                FingerWrench(rng.normal(0.0, 5.0, 3), rng.normal(0.0, 0.05, 3), f, 0.0)
                for f in FINGERS
            )
            fast = grasp_measurement(left, right, backend.T_grasp_finger)
            pads = [pad_wrench_on_object(w, backend.T_grasp_finger(w.frame)) for w in (left, right)]
            assert fast == combine_fingers(*pads[0], *pads[1])
