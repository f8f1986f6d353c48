"""One seeded variation of a task: the truths a trial runs against, drawn within a spread.

Per job the true pose relative to the rough pick pose (`sim_offset`, T_rough_true) and, when
asked, a moved rough pick pose (T_world_object, what perception says); per product the true μ
and β_A; and the seed of the simulator's noise. Trial `i` of campaign seed `S` draws from
numpy's generator seeded `[S, i]`, every number always in the same order, so a trial is
reproduced alone and turning one spread on leaves the others' draws unchanged.

A variation is applied through the config models (copies; nothing is written to a file).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from pydantic import Field

from runner.campaign.exceptions import VariationMismatchError
from runner.campaign.spread import PlanarSpread, Spread
from runner.config import LoadedTask
from runner.config.object import ObjectConfig
from runner.config.task import Job
from runner.config.types import NonNegativeFloat, Pose, PositiveFloat, StrictModel

NOISE_SEEDS = 2**31  # simulator noise seeds are drawn from [0, NOISE_SEEDS)


class JobTruth(StrictModel):
    """One job's drawn poses; None keeps the task's own."""

    sim_offset: Pose | None = Field(
        default=None,
        description=(
            "T_rough_true: where the product really stands relative to the rough pick pose "
            "(the task's `sim_offset`)."
        ),
    )
    pick: Pose | None = Field(
        default=None,
        description=(
            "The rough pick pose T_world_object the trial plans from (the task's `pick`), moved by "
            "the perception spread."
        ),
    )


class ProductTruth(StrictModel):
    """One product's drawn true friction (its `sim.mu`, `sim.beta_A`)."""

    mu: PositiveFloat = Field(description="True friction coefficient pad/product [-].")
    beta_A: NonNegativeFloat = Field(description="True viscous coefficient per area [N s/m^3].")


class Variation(StrictModel):
    """What trial `trial` of a campaign of seed `seed` runs against."""

    trial: int = Field(ge=0, description="Index of the trial in its campaign.")
    seed: int = Field(ge=0, description="The campaign's seed.")
    noise_seed: int = Field(ge=0, description="Seed of the simulator's noise (sensors, contact).")
    jobs: dict[str, JobTruth] = Field(
        default_factory=dict, description="Per job name, its drawn poses."
    )
    products: dict[str, ProductTruth] = Field(
        default_factory=dict, description="Per product name, its true friction."
    )


def draw(loaded: LoadedTask, spread: Spread, seed: int, trial: int) -> Variation:
    """Trial `trial`'s variation of the task within `spread` (seeded by [seed, trial])."""
    rng = np.random.default_rng([seed, trial])
    noise_seed = int(rng.integers(NOISE_SEEDS))
    jobs = {job.name: _job_truth(job, spread, rng) for job in loaded.task.jobs}
    names = sorted({job.product for job in loaded.task.jobs})
    products = {name: _product_truth(loaded.products[name], spread.mu, rng) for name in names}
    kept = {name: truth for name, truth in products.items() if truth is not None}
    return Variation(trial=trial, seed=seed, noise_seed=noise_seed, jobs=jobs, products=kept)


def _unit(rng: np.random.Generator) -> tuple[float, float, float]:
    """Three uniform draws in [-1, 1]."""
    return tuple(float(u) for u in rng.uniform(-1.0, 1.0, 3))


def _job_truth(job: Job, spread: Spread, rng: np.random.Generator) -> JobTruth:
    offset, shift = _unit(rng), _unit(rng)  # both drawn always: the order never changes
    sim_offset = None if spread.pose is None else _planar_pose(offset, spread.pose)
    pick = None if spread.pick is None else moved(job.pick, _planar_pose(shift, spread.pick))
    return JobTruth(sim_offset=sim_offset, pick=pick)


def _planar_pose(unit: tuple[float, float, float], spread: PlanarSpread) -> Pose:
    """(x, y, yaw) = unit scaled by the spread, as a Pose."""
    x, y, yaw = unit[0] * spread.xy, unit[1] * spread.xy, unit[2] * spread.yaw
    return Pose(xyz=[x, y, 0.0], rpy=[0.0, 0.0, yaw])


def _product_truth(
    product: ObjectConfig, fraction: float | None, rng: np.random.Generator
) -> ProductTruth | None:
    u_mu, u_beta = (float(u) for u in rng.uniform(-1.0, 1.0, 2))
    if fraction is None:
        return None
    return ProductTruth(
        mu=product.mu * (1 + u_mu * fraction), beta_A=product.beta_A * (1 + u_beta * fraction)
    )


def moved(pick: Pose, shift: Pose) -> Pose:
    """The world pose `pick` translated by shift's xy and turned by its yaw about the world z."""
    dx, dy, _ = shift.xyz
    dyaw = shift.rpy[2]
    xyz = [pick.xyz[0] + dx, pick.xyz[1] + dy, pick.xyz[2]]
    if pick.quat is None:  # Rz(d) Rz(y) Ry(p) Rx(r) = Rz(y + d) Ry(p) Rx(r)
        roll, pitch, yaw = pick.rpy or (0.0, 0.0, 0.0)
        return Pose(xyz=xyz, rpy=[roll, pitch, yaw + dyaw])
    return Pose(xyz=xyz, quat=_turned(pick.quat, dyaw))


def _turned(quat: list[float], yaw: float) -> list[float]:
    """q_z(yaw) ⊗ quat, both [w, x, y, z]."""
    c, s = math.cos(yaw / 2), math.sin(yaw / 2)
    w, x, y, z = quat
    return [c * w - s * z, c * x - s * y, c * y + s * x, c * z + s * w]


def apply(loaded: LoadedTask, variation: Variation) -> LoadedTask:
    """The task with the variation's truths in place of its own (model copies)."""
    _check_names("jobs", list(variation.jobs), [j.name for j in loaded.task.jobs])
    _check_names("products", list(variation.products), list(loaded.products))
    jobs = [_varied_job(job, variation.jobs.get(job.name)) for job in loaded.task.jobs]
    products = {
        name: _varied_product(p, variation.products.get(name))
        for name, p in loaded.products.items()
    }
    task = loaded.task.model_copy(update={"jobs": jobs})
    return dataclasses.replace(loaded, task=task, products=products)


def _check_names(what: str, named: list[str], valid: list[str]) -> None:
    unknown = [name for name in named if name not in valid]
    if unknown:
        raise VariationMismatchError(what, unknown, valid)


def _varied_job(job: Job, truth: JobTruth | None) -> Job:
    if truth is None:
        return job
    update = {"sim_offset": truth.sim_offset} if truth.sim_offset is not None else {}
    update |= {"pick": truth.pick} if truth.pick is not None else {}
    return job.model_copy(update=update)


def _varied_product(product: ObjectConfig, truth: ProductTruth | None) -> ObjectConfig:
    if truth is None:
        return product
    sim = product.sim.model_copy(update={"mu": truth.mu, "beta_A": truth.beta_A})
    return product.model_copy(update={"sim": sim})
