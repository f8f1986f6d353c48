"""What `validate` needs to know of a URDF: its moving joints and its frame names."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path
from typing import NamedTuple

ARM_JOINT_TYPES = ("revolute", "continuous")


class UrdfSummary(NamedTuple):
    """Names read from a URDF without building a model."""

    arm_joints: list[str]  # revolute/continuous joints in file order
    frames: set[str]  # link and joint names, the frames Pinocchio will know


def read_urdf_summary(path: Path) -> UrdfSummary:
    """Parse `path`; raises ValueError with the parser's words when it is not a URDF."""
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as exc:
        raise ValueError(f"URDF {path.name} is not valid XML: {exc}") from None
    if root.tag != "robot":
        raise ValueError(f"URDF {path.name} has root element <{root.tag}>, expected <robot>")
    joints = root.findall("joint")
    arm = [j.get("name", "") for j in joints if j.get("type") in ARM_JOINT_TYPES]
    frames = {e.get("name", "") for e in root.findall("link")} | {j.get("name", "") for j in joints}
    return UrdfSummary(arm, frames)
