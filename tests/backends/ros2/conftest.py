"""Fixtures of the ros2 backend tests: a unique DDS domain per test (loopback only), the shipped
cell on it, and the simulator served over it by a SimDriver in a thread."""

from __future__ import annotations

import itertools
import os
import threading

import pytest

from runner.backends.ros2.plugin import ros2_backend, with_domain
from runner.backends.ros2.sim_driver import SimDriver
from runner.backends.sim.plugin import sim_backend
from tests.shipped import shipped_cell

_domains = itertools.count()


def unique_domain() -> int:
    """A DDS domain id no other test of this session uses (and, by the pid, few others)."""
    return 1 + (os.getpid() * 7 + next(_domains)) % 200


@pytest.fixture
def cell():
    """The shipped action_cube cell on a domain of its own."""
    return with_domain(shipped_cell(), unique_domain())


class ServedCell:
    """A SimDriver ticking in a thread until stopped."""

    def __init__(self, cell, **driver) -> None:
        self.driver = SimDriver(sim_backend(cell), cell, **driver)
        self._stop = threading.Event()
        self.thread = threading.Thread(target=self.driver.serve, args=(self._stop.is_set,))
        self.thread.start()

    def stop(self) -> None:
        self._stop.set()
        self.thread.join(timeout=10)


@pytest.fixture
def served(cell):
    """The simulator of `cell` served over DDS (10 Hz frames)."""
    serving = ServedCell(cell)
    yield serving
    serving.stop()


@pytest.fixture
def backend(cell, served):
    """A connected Ros2Backend on the served cell; closed after the test."""
    b = ros2_backend(cell)
    b.connect()
    yield b
    b.close()
