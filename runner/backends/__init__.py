"""Backends the executor runs on: the `Backend` protocol and its embedded simulator (`sim/`)."""

from runner.backends.base import (
    FINGERS,
    Backend,
    BackendEvent,
    FingerWrench,
    GripperState,
    Intrinsics,
    JointState,
    RGBDImage,
    WristWrench,
    pad_wrench_on_object,
)

__all__ = ["FINGERS", "Backend", "BackendEvent", "FingerWrench", "GripperState", "Intrinsics", "JointState",
           "RGBDImage", "WristWrench", "pad_wrench_on_object"]
