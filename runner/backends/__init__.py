"""Backends the executor runs on: the embedded simulator (`sim/`), the built-in `sim` plugin.

The contract they implement lives in `runner.api` (`runner.api.backend.Backend`); plugins are
found by `runner.backend_registry`.
"""
