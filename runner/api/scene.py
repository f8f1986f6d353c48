"""Filling the scene of a backend that has one (runner.api.backend.SceneBackend, a simulator):
the task's stock standing in its facings before the first job.

Re-export of runner.execution.product_stager; a backend imports it from here.
"""

from runner.execution.product_stager import stage_stock

__all__ = ["stage_stock"]
