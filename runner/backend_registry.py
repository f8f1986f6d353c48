"""Backend plugins: the built-in `sim`, third parties by the entry-point group "shelfbot.backends".

A backend plugin is a factory `factory(cell, seed=0) -> Backend` (runner.api.backend.BackendFactory):
a function, or a class whose constructor takes those. Third-party factories are checked when they
register (the stevedore/pluggy discipline): one that cannot be called so is refused with a
RegistryError naming it. The built-in is declared ('module:attribute') and imported on first use:
validating a cell needs none of the simulator.
"""

from __future__ import annotations

import functools
import importlib
import inspect
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from importlib.metadata import EntryPoint, entry_points
from typing import Any, NamedTuple

from runner.api.backend import Backend, BackendFactory
from runner.registry import RegistryError, UnknownNameError

ENTRY_POINT_GROUP = "shelfbot.backends"
DEFAULT_BACKEND = "sim"


class BackendPluginError(RegistryError):
    """A backend plugin is malformed, cannot be imported or clashes with another one; names it."""

    def __init__(self, message: str, *, backend: str, origin: str) -> None:
        super().__init__(message, skill=backend, origin=origin, what="backend")
        self.backend = backend


class UnknownBackendError(UnknownNameError):
    """A cell or `--backend` names a backend nobody registered; lists the registered ones."""

    what = "backend"


class BackendDeclaration(NamedTuple):
    """A backend known before its factory is imported: name, factory as 'module:attribute', summary."""

    name: str
    implementation: str
    summary: str


BUILTIN_BACKENDS: tuple[BackendDeclaration, ...] = (
    BackendDeclaration(
        "sim",
        "runner.backends.sim.plugin:sim_backend",
        "The embedded simulator: soft pads, WSG-50 gripper, tactile fingers, RGB-D camera, "
        "quasi-static scene.",
    ),
    BackendDeclaration(
        "ros2",
        "runner.backends.ros2.plugin:ros2_backend",
        "A ROS 2 cell over Cyclone DDS (the cell's `ros2:` topics; loopback unless it says).",
    ),
    BackendDeclaration(
        "replay",
        "runner.backends.ros2.plugin:replay_backend",
        "A ros2 run's bag (SHELFBOT_REPLAY_BAG) replayed offline: estimation and control re-run, "
        "commands compared with the recorded ones.",
    ),
)


def _checked_factory(factory: Any, name: str, origin: str) -> BackendFactory:
    """`factory` when it can be called as factory(cell, seed=0); BackendPluginError otherwise."""
    try:
        inspect.signature(factory).bind(object(), seed=0)
    except (TypeError, ValueError):
        raise BackendPluginError(
            f"{factory!r} cannot be called as factory(cell, seed=0) -> Backend",
            backend=name,
            origin=origin,
        ) from None
    return factory


def _summary(factory: Any) -> str:
    """The first line of the factory's docstring ('' without one)."""
    doc = inspect.getdoc(factory) or ""
    return doc.strip().splitlines()[0] if doc.strip() else ""


def _import(declaration: BackendDeclaration, origin: str) -> BackendFactory:
    """The declared factory, imported and checked; BackendPluginError when that fails."""
    module_name, _, attribute = declaration.implementation.partition(":")
    try:
        factory = getattr(importlib.import_module(module_name), attribute)
    except Exception as exc:  # a broken environment surfaces where the backend is first used
        raise BackendPluginError(
            f"cannot be imported: {exc}", backend=declaration.name, origin=origin
        ) from exc
    return _checked_factory(factory, declaration.name, origin)


@dataclass(frozen=True)
class BackendInfo:
    """One registered backend: its name, summary, where it came from, and its factory."""

    name: str
    summary: str
    origin: str
    load: Callable[[], BackendFactory] = field(repr=False, compare=False)
    implementation: str = ""

    @property
    def factory(self) -> BackendFactory:
        """The plugin's factory; a declared one is imported here, the first time it is asked for."""
        return self.load()

    def create(self, cell, seed: int = 0) -> Backend:
        """The (not yet connected) backend of `cell`; BackendPluginError unless it is a `Backend`."""
        backend = self.factory(cell, seed=seed)
        missing = [m for m in _protocol_members() if not hasattr(backend, m)]
        if missing:
            raise BackendPluginError(
                f"built a {type(backend).__name__} lacking {', '.join(missing)} "
                "of the Backend protocol",
                backend=self.name,
                origin=self.origin,
            )
        return backend


@functools.cache
def _protocol_members() -> tuple[str, ...]:
    """The attributes and methods a Backend has (runner.api.backend.Backend)."""
    own = {*Backend.__annotations__, *(k for k, v in vars(Backend).items() if callable(v))}
    return tuple(sorted(m for m in own if not m.startswith("_")))


class BackendRegistry:
    """The backends a cell or `run --backend` may name, keyed by name."""

    def __init__(self) -> None:
        self._backends: dict[str, BackendInfo] = {}

    @classmethod
    def default(cls) -> BackendRegistry:
        """The built-in backends plus every installed `shelfbot.backends` entry point."""
        registry = cls()
        for declaration in BUILTIN_BACKENDS:
            registry.declare(declaration)
        registry.register_entry_points(entry_points(group=ENTRY_POINT_GROUP))
        return registry

    def declare(self, declaration: BackendDeclaration) -> BackendInfo:
        """Add a backend whose factory is imported on first use."""
        origin = f"built-in {declaration.implementation}"
        load = functools.cache(functools.partial(_import, declaration, origin))
        info = BackendInfo(
            declaration.name, declaration.summary, origin, load, declaration.implementation
        )
        return self._add(info)

    def register_entry_points(self, found: Iterable[EntryPoint]) -> None:
        """Load, check and add the backends of entry points (the group's, or any given)."""
        for ep in found:
            known = self._backends.get(ep.name)
            if known is not None and known.implementation == ep.value:
                continue  # the built-in's own entry point: same plugin, still imported on first use
            origin = f"entry point {ep.name} = {ep.value}"
            try:
                factory = ep.load()
            except Exception as exc:  # a broken plugin must not take the CLI down
                raise BackendPluginError(
                    f"cannot be imported: {exc}", backend=ep.name, origin=origin
                ) from exc
            self.register(ep.name, factory, origin=origin)

    def register(self, name: str, factory: Any, *, origin: str = "code") -> BackendInfo:
        """Check and add one backend factory; BackendPluginError when malformed or the name is taken."""
        if not isinstance(name, str) or not name.isidentifier():
            raise BackendPluginError(
                "needs a name that is an identifier", backend=str(name), origin=origin
            )
        checked = _checked_factory(factory, name, origin)
        if name in self._backends and self._backends[name].load() is not factory:
            raise BackendPluginError(
                f"name already taken by {self._backends[name].origin}", backend=name, origin=origin
            )
        return self._add(BackendInfo(name, _summary(factory), origin, lambda: checked))

    def _add(self, info: BackendInfo) -> BackendInfo:
        self._backends[info.name] = info
        return info

    def get(self, name: str) -> BackendInfo:
        """The backend `name`; UnknownBackendError lists the registered names."""
        if name not in self._backends:
            raise UnknownBackendError(name, self._backends)
        return self._backends[name]

    def names(self) -> list[str]:
        """Registered backend names, sorted."""
        return sorted(self._backends)

    def __contains__(self, name: object) -> bool:
        return name in self._backends
