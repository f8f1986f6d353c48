"""The plant and the controller's parameters of the chapter 3 experiments, each from its own source.

The plant is the cell's `sim:` truth (pads and sensors) holding a resin block whose true μ, β_A
are the block's own (not table 3.1). The controller believes the cell's `pad:` block and gets
μ, β_A either by the project's rub calibration of appendix B.2 (skills.rub_calibration, what
`shelfbot calibrate` runs) on that same plant and block ("calibrated"), or copied from the
block's truth ("copied", the comparison a real cell cannot make).
"""

from __future__ import annotations

from pathlib import Path
from typing import Literal, NamedTuple

import numpy as np

from runner.backends.sim.contact_patch import PadParams
from runner.backends.sim.gripper import GripperParams
from runner.backends.sim.object_truth import ObjectTruth, truth_from_config
from runner.backends.sim.sim_backend import SimBackend
from runner.backends.sim.simulator import SimParams, Simulator
from runner.backends.sim.tactile_sensor import TactileParams
from runner.config.cell import CellConfig
from runner.config.loader import ConfigLoader
from runner.config.object import ObjectConfig
from runner.registry import SkillRegistry
from skills.contact import ContactParams
from skills.rub_calibration import calibrate_on

CELL = Path(__file__).resolve().parents[1] / "cells" / "action_cube.yaml"
BLOCK_SIZE = (0.15, 0.03, 0.05)  # resin block [m]: length x, thickness y, height z
BLOCK_MASS = 0.2  # [kg]
BLOCK_MU, BLOCK_BETA_A = 0.66, 3.8e5  # the block's truth [-], [N s/m^3]: not table 3.1's
TABLE_3_1_MU, TABLE_3_1_BETA_A = 0.61, 4.4e5  # what a catalogue (the thesis' block) says
GRAVITY = 9.81  # [m/s^2]
LET_GO, SETTLE = 0.5, 0.5  # [s] the experimenter's hand lets go smoothly, then the block rests
Source = Literal["calibrated", "copied"]


class Bench(NamedTuple):
    """The plant's cell and block truth, the controller's contact parameters, and their source."""

    cell: CellConfig
    truth: ObjectTruth
    controller: ContactParams
    source: Source


def load_cell(path: Path = CELL) -> CellConfig:
    """The cell the experiments run in (its `sim:` truth: the plant; `pad:`: the controller)."""
    loader = ConfigLoader(SkillRegistry())
    cell = loader.load(path, "cell")
    if cell is None:
        raise SystemExit("\n".join(str(i) for i in loader.issues))
    return cell


def resin_block(gravity_torque: float) -> ObjectConfig:
    """The block of section 3.4.1 as a product, gripped mid-height with its CoM
    gravity_torque / (m g) [m] along its length from the pad centre. Grasp frame: x along the
    block, y up, z = -y_object. Built in code, not loaded: its pre-grasp names no image file
    (nothing here looks at it)."""
    offset = gravity_torque / (BLOCK_MASS * GRAVITY)
    length, thickness, height = BLOCK_SIZE
    grasp = {"xyz": [-offset, 0.0, height / 2.0], "rpy": [1.5707963267948966, 0.0, 0.0]}
    return ObjectConfig.model_validate(
        {
            "kind": "object",
            "name": "resin_block",
            "geometry": {"type": "box", "size": [length, thickness, height]},
            "mu": TABLE_3_1_MU,
            "beta_A": TABLE_3_1_BETA_A,
            "com": [0.0, 0.0, height / 2.0],
            "mass": BLOCK_MASS,
            "grasps": [{"name": "side", "pose": grasp, "pregrasp": {"pose": grasp, "image": "-"}}],
            "sim": {
                "mass": BLOCK_MASS,
                "com": [0.0, 0.0, height / 2.0],
                "mu": BLOCK_MU,
                "beta_A": BLOCK_BETA_A,
            },
        }
    )


def block_truth(block: ObjectConfig) -> ObjectTruth:
    """The plant's ObjectTruth of the block in its grasp."""
    return truth_from_config(block, block.grasps[0].pose.matrix())


def calibrated_friction(cell: CellConfig, block: ObjectConfig, seed: int) -> tuple[float, float]:
    """μ, β_A by the rub of appendix B.2 on the simulated cell holding the block (its vise)."""
    backend = SimBackend.from_cell(cell, seed=seed)
    fit = calibrate_on(backend, cell, block).fit
    return fit.mu, fit.beta_A


def controller_params(
    cell: CellConfig, block: ObjectConfig, source: Source, seed: int
) -> ContactParams:
    """The controller's contact parameters: the cell's believed pad, μ and β_A from `source`."""
    if source == "calibrated":
        mu, beta_A = calibrated_friction(cell, block, seed)
    else:
        mu, beta_A = block.sim.mu, block.sim.beta_A
    pad = cell.pad
    return ContactParams(mu=mu, beta_A=beta_A, delta=pad.delta, gamma=pad.gamma, k=pad.k)


def make_bench(gravity_torque: float, source: Source, seed: int) -> Bench:
    """The plant (cell truth, block truth) and the controller's parameters from `source`."""
    cell, block = load_cell(), resin_block(gravity_torque)
    return Bench(cell, block_truth(block), controller_params(cell, block, source, seed), source)


def still_gripper(
    bench: Bench, R_world_grasp: np.ndarray, f_n: float, seed: int, carried: float = 0.0
) -> Simulator:
    """The still gripper of section 3.4.1 holding the block with f_n [N] per pad: the cell's truth.

    The hand that put the block there lets go of all but the share `carried` [-] of its weight."""
    truth = bench.cell.sim
    sim = Simulator(
        PadParams.from_truth(truth.pad),
        GripperParams.from_config(bench.cell.gripper),
        TactileParams.from_truth(truth.tactile),
        SimParams(seed=seed),
        R_world_grasp=R_world_grasp,
        width=0.05,
    )
    sim.attach(bench.truth, f_n=f_n)
    let_go(sim, bench.truth.mass, carried)
    return sim


def carry(sim: Simulator, mass: float, share: float) -> None:
    """A support at the block's CoM carrying `share` [-] of its weight (mass [kg])."""
    s_x, s_y, _ = sim.object.specific_load(sim.motion)
    sim.object.set_external_wrench((-share * mass * s_x, -share * mass * s_y, 0.0))


def let_go(sim: Simulator, mass: float, carried: float = 0.0, step: float = 2e-3) -> None:
    """The hand that placed the block between the pads carries its weight and lets go of it down to
    `carried` over LET_GO [s] (a half cosine); the block rests SETTLE [s]. The experiment starts
    from the pads' static twist, not from a soft pad ringing under a weight dropped on it."""
    ticks = round(LET_GO / step)
    for i in range(ticks):
        carry(sim, mass, carried + (1.0 - carried) * 0.5 * (1.0 + np.cos(np.pi * i / ticks)))
        sim.advance(step)
    carry(sim, mass, carried)
    sim.advance(SETTLE)


def plant_report(bench: Bench) -> dict:
    """Where the plant's and the controller's numbers came from, for metrics.json."""
    pad, c = bench.cell.sim.pad, bench.controller
    return {
        "controller_params_source": bench.source,
        "controller": {"mu": c.mu, "beta_A": c.beta_A, "k": c.k, "delta": c.delta},
        "plant": {
            "mu": bench.truth.mu,
            "beta_A": bench.truth.beta_A,
            "k": pad.k,
            "delta": pad.delta,
            "pad_torsional_stiffness": pad.torsional_stiffness(),
            "source": f"{CELL.name} sim: block and the resin block's truth",
        },
    }
