"""The shipped task's fixtures, shared with tests/execution (one definition, in its conftest)."""

from tests.execution.conftest import registry, shipped, standing  # noqa: F401
