"""Backend plugins: the built-in `sim`, entry points checked when they register, named refusals."""

from __future__ import annotations

import sys
import textwrap
from importlib.metadata import EntryPoint, distributions
from pathlib import Path

import pytest

from runner.backend_registry import (
    ENTRY_POINT_GROUP,
    BackendPluginError,
    BackendRegistry,
    UnknownBackendError,
)
from runner.config.loader import ConfigLoader
from runner.registry import RegistryError, SkillRegistry

ROOT = Path(__file__).resolve().parents[1]

PLUGIN = textwrap.dedent('''
    """A backend package of a third party."""


    def good(cell, seed=0):
        """A backend that is not there: what the factory returned is checked when it is created."""
        return object()


    def no_cell():
        """Takes no cell."""
''')


@pytest.fixture
def plugin_dist(tmp_path, monkeypatch):
    """An installed distribution (a real dist-info folder on sys.path) declaring two backends."""
    (tmp_path / "acme_backend.py").write_text(PLUGIN)
    info = tmp_path / "acme_backend-1.0.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: acme-backend\nVersion: 1.0\n")
    (info / "entry_points.txt").write_text(
        f"[{ENTRY_POINT_GROUP}]\nacme = acme_backend:good\nbroken = acme_backend:no_cell\n"
    )
    monkeypatch.syspath_prepend(str(tmp_path))
    yield tmp_path
    sys.modules.pop("acme_backend", None)


def _entry_points(path, name: str) -> list[EntryPoint]:
    dist = next(d for d in distributions(path=[str(path)]) if d.metadata["Name"] == "acme-backend")
    return [ep for ep in dist.entry_points if ep.group == ENTRY_POINT_GROUP and ep.name == name]


def test_the_default_registry_has_the_simulator_without_importing_it():
    registry = BackendRegistry.default()
    assert "sim" in registry.names()
    assert registry.get("sim").summary.startswith("The embedded simulator")
    assert registry.get("sim").origin.startswith("built-in runner.backends.sim.plugin")


def test_the_builtin_entry_point_is_the_builtin_itself():
    registry = BackendRegistry.default()
    own = EntryPoint("sim", "runner.backends.sim.plugin:sim_backend", ENTRY_POINT_GROUP)
    registry.register_entry_points([own])
    assert registry.get("sim").origin.startswith("built-in")


def test_an_installed_plugin_registers_from_its_dist_info(plugin_dist):
    registry = BackendRegistry()
    registry.register_entry_points(_entry_points(plugin_dist, "acme"))
    info = registry.get("acme")
    assert info.origin == "entry point acme = acme_backend:good"
    assert info.summary.startswith("A backend that is not there")


def test_a_plugin_whose_factory_takes_no_cell_is_refused_naming_it(plugin_dist):
    registry = BackendRegistry()
    with pytest.raises(
        RegistryError,
        match=r"backend 'broken' from entry point broken = acme_backend:no_cell: "
        r".*cannot be called as factory\(cell, seed=0\)",
    ):
        registry.register_entry_points(_entry_points(plugin_dist, "broken"))
    assert "broken" not in registry


def test_a_plugin_that_cannot_be_imported_is_refused_naming_it():
    missing = EntryPoint("ghost", "no_such_module_anywhere:factory", ENTRY_POINT_GROUP)
    with pytest.raises(
        BackendPluginError, match="backend 'ghost' from entry point .* cannot be imported"
    ):
        BackendRegistry().register_entry_points([missing])


def test_a_factory_that_builds_no_backend_is_refused_with_what_it_lacks(plugin_dist):
    registry = BackendRegistry()
    registry.register_entry_points(_entry_points(plugin_dist, "acme"))
    with pytest.raises(
        BackendPluginError, match=r"built a object lacking .*advance.*connect.*fault"
    ):
        registry.get("acme").create(cell=None)


def test_two_plugins_may_not_share_a_name():
    registry = BackendRegistry()
    registry.register("arm", lambda cell, seed=0: None)
    with pytest.raises(BackendPluginError, match="name already taken by code"):
        registry.register("arm", lambda cell, seed=0: None, origin="entry point arm = other:f")


def test_an_unknown_backend_lists_the_registered_ones():
    with pytest.raises(
        UnknownBackendError,
        match="unknown backend 'hardware'; registered backends: replay, ros2, sim",
    ):
        BackendRegistry.default().get("hardware")


def test_the_simulator_plugin_builds_a_backend_of_the_cell():
    cell = ConfigLoader(SkillRegistry()).load(ROOT / "cells" / "action_cube.yaml", "cell")
    backend = BackendRegistry.default().get("sim").create(cell, seed=3)
    backend.connect()
    assert backend.fault() is None
    backend.close()
    assert backend.joint_state().position.shape == (len(cell.robot.home),)
