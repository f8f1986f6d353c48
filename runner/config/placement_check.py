"""Static checks of where a task's products stand: facings claimed twice, products inside fixtures.

What the configuration alone decides is caught here, before any planning: a job placing into a
facing the stock (or an earlier job) already fills, and a product box that, at its target or its
pick pose, sinks into a board, a panel, another fixture or a product already standing there.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import NamedTuple

from runner.config.cell import CellConfig
from runner.config.exceptions import ConfigIssue
from runner.config.fixture import Box
from runner.config.object import ObjectConfig
from runner.config.product_box import (
    CONTACT_ALLOWANCE,
    T_world_target,
    at_target,
    overlap_depth,
    placed_words,
    product_box,
    product_size,
    stock_words,
    target_words,
)
from runner.config.task import Job, StockItem, TaskConfig
from runner.config.yaml_source import DataPath, YamlSource

Products = dict[str, ObjectConfig]


class Claim(NamedTuple):
    """Who fills a facing, in short words ("job 'a' (jobs[0])"), and the box standing there (world frame)."""

    who: str
    box: Box


def _stock_claim(cell: CellConfig, products: Products, i: int, item: StockItem) -> Claim:
    T = cell.fixture(item.fixture).T_world_slot(item.layer, item.facing)
    box = product_box(f"stock{i}/{item.product}", products[item.product], T, stock_words(i, item))
    return Claim(f"stocked with {item.product} (stock[{i}])", box)


def _job_claim(cell: CellConfig, products: Products, i: int, job: Job) -> Claim:
    product = products[job.product]
    T = T_world_target(cell, job.place, product)
    box = product_box(f"placed/{job.name}", product, T, placed_words(job))
    return Claim(f"claimed by job {job.name!r} (jobs[{i}])", box)


def _inside(what: str, box: Box, obstacles: Iterable[Box]) -> list[str]:
    """What the box sinks into by more than the contact allowance, one message each."""
    messages = []
    for other in obstacles:
        depth = overlap_depth(box, other)
        if depth > CONTACT_ALLOWANCE:
            messages.append(f"{what} would be {depth * 1000:.0f} mm inside {other.words}")
    return messages


def _sized(product: ObjectConfig) -> str:
    size = [round(float(x), 3) for x in product_size(product)]
    return f"the {product.name} (size {size} m)"


class PlacementCheck:
    """Walks the stock, then the jobs in order, keeping which facings are filled and what stands where."""

    def __init__(self, src: YamlSource, cell: CellConfig, products: Products) -> None:
        self.src, self.cell, self.products = src, cell, products
        self.fixtures = [b for f in cell.fixtures for b in f.collision_boxes()]
        self.claims: dict[tuple, Claim] = {}
        self.issues: list[ConfigIssue] = []

    def standing(self) -> list[Box]:
        """Boxes a new product must stay out of: fixtures and every product already placed."""
        return [*self.fixtures, *(c.box for c in self.claims.values())]

    def report(self, path: DataPath, messages: list[str], rule: str = "placement.overlap") -> None:
        self.issues += [self.src.issue(path, m, rule=rule) for m in messages]

    def claim(self, path: DataPath, slot: tuple, target: str, claim: Claim, what: str) -> None:
        """Fill a facing (or a desk's one place), unless it is filled or the product sinks into something."""
        if slot in self.claims:
            self.report(path, [f"{target} is already {self.claims[slot].who}"], "placement.taken")
            return
        self.report(path, _inside(what, claim.box, self.standing()))
        self.claims[slot] = claim

    def stock(self, i: int, item: StockItem) -> None:
        target = target_words(item)
        what = f"{_sized(self.products[item.product])} stocked {at_target(item)}"
        self.claim(
            ("stock", i),
            (item.fixture, item.layer, item.facing, None),
            target,
            _stock_claim(self.cell, self.products, i, item),
            what,
        )

    def job(self, i: int, job: Job) -> None:
        product = self.products[job.product]
        pick = product_box(f"pick/{product.name}", product, job.pick.matrix())
        self.report(
            ("jobs", i, "pick"), _inside(f"{_sized(product)} at its pick pose", pick, self.fixtures)
        )
        t = job.place
        self.claim(
            ("jobs", i, "place"),
            (t.fixture, t.layer, t.facing, None if t.at is None else tuple(t.at.xyz)),
            target_words(t),
            _job_claim(self.cell, self.products, i, job),
            f"{_sized(product)} placed {at_target(t)}",
        )


def check_placements(
    src: YamlSource, task: TaskConfig, cell: CellConfig, products: Products
) -> list[ConfigIssue]:
    """Every product must go into a free facing and stand clear of fixtures and other products."""
    check = PlacementCheck(src, cell, products)
    for i, item in enumerate(task.stock):
        check.stock(i, item)
    for i, job in enumerate(task.jobs):
        check.job(i, job)
    return check.issues
