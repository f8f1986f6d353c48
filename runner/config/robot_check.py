"""Whether a cell's robot is one the engine can drive: its URDF loaded as `run` loads it.

The URDF is parsed by Pinocchio, models and collision shapes, as `Robot.load` parses it; what it
cannot load becomes located issues at the cell's `robot.urdf` line, or at the URDF's own line where
one element is at fault. Then every name the cell gives (runner.api.RobotSpec: arm and finger
joints, hand and pad links, grasp and camera frames) is checked against that model, each at its
own line in the cell, listing the names the URDF has; and home and the acceleration limits must
have one value per arm joint, home within the joint limits.
"""

from __future__ import annotations

import difflib
from pathlib import Path
from typing import NamedTuple

import pinocchio as pin

from runner.api.robot_spec import joint_positions
from runner.config.captured_stderr import captured_stderr
from runner.config.cell import CellConfig
from runner.config.exceptions import ConfigIssue
from runner.config.urdf_source import UrdfLink, UrdfSource, UrdfSyntaxError, read_urdf
from runner.config.yaml_source import Position, YamlSource
from runner.robot import link_names

URDF_FIELD = ("robot", "urdf")


class UrdfCheck(NamedTuple):
    """One URDF loaded as `run` loads it: its kinematic model, or why not."""

    model: pin.Model | None
    problems: list[str]  # said at the cell's robot.urdf line
    located: list[ConfigIssue]  # said at the URDF's own lines


def _listing(names: list[str]) -> str:
    return ", ".join(names) or "(none)"


def _did_you_mean(name: str, valid: list[str]) -> str:
    close = difflib.get_close_matches(name, valid, n=1)
    return f" (did you mean {close[0]!r}?)" if close else ""


def _reference_issue(
    source: UrdfSource, joint: str, role: str, ref: UrdfLink | None, at: Position
) -> list[ConfigIssue]:
    links = [link.name for link in source.links]
    if ref is None:
        return [source.issue(at, f"joint {joint}", f"has no <{role}> link", "urdf.missing_link")]
    if ref.name in links:
        return []
    hint = _did_you_mean(ref.name, links)
    message = f"{role} link {ref.name!r} does not exist{hint}; links: {_listing(links)}"
    return [source.issue(ref.at, f"joint {joint}", message, "urdf.missing_link")]


def _duplicate_issues(source: UrdfSource) -> list[ConfigIssue]:
    issues, first = [], {}
    for kind, items in (("link", source.links), ("joint", source.joints)):
        for item in items:
            seen = first.setdefault((kind, item.name), item.at)
            if seen != item.at:
                message = f"defined twice; first at line {seen.line}"
                rule = f"urdf.duplicate_{kind}"
                issues.append(source.issue(item.at, f"{kind} {item.name}", message, rule))
    return issues


def structure_issues(source: UrdfSource) -> list[ConfigIssue]:
    """Joints that join links the URDF does not define, and names defined twice (Pinocchio's parser
    rejects both without saying where)."""
    issues = _duplicate_issues(source)
    for j in source.joints:
        issues += _reference_issue(source, j.name, "parent", j.parent, j.at)
        issues += _reference_issue(source, j.name, "child", j.child, j.at)
    return issues


def _parser_reason(said: list[str], exc: Exception) -> str:
    """urdfdom's own words (its `Error:` lines) when it printed any, else the exception's."""
    words = [line.removeprefix("Error:").strip() for line in said if line.startswith("Error:")]
    return "; ".join(words) or str(exc)


def _load(path: Path) -> UrdfCheck:
    with captured_stderr() as said:
        try:
            model = pin.buildModelFromUrdf(str(path))
            pin.buildGeomFromUrdf(model, str(path), pin.COLLISION)
            return UrdfCheck(model, [], [])
        except (ValueError, RuntimeError) as exc:
            error = exc
    return UrdfCheck(
        None, [f"Pinocchio cannot load {path.name}: {_parser_reason(said, error)}"], []
    )


def check_urdf(path: Path) -> UrdfCheck:
    """Read `path` with locations, then load it with Pinocchio when its structure is sound."""
    try:
        source = read_urdf(path)
    except UrdfSyntaxError as exc:
        return UrdfCheck(
            None,
            [f"{path.name} is not a URDF (see its errors)"],
            [ConfigIssue(path, exc.at.line, exc.at.col, "", str(exc), "urdf.syntax")],
        )
    located = structure_issues(source)
    if located:
        return UrdfCheck(None, [f"{path.name} does not load (see its errors)"], located)
    return _load(path)


def _missing(
    src: YamlSource, key: str, names: list[str], valid: list[str], what: str, urdf: Path
) -> list[ConfigIssue]:
    """An issue at robot.<key>[i] for each name that is not one of `valid`."""
    return [
        src.issue(
            ("robot", key, i),
            f"{what} {name!r} is not in {urdf.name}"
            f"{_did_you_mean(name, valid)}; {what}s: {_listing(valid)}",
            rule=f"urdf.missing_{what}",
        )
        for i, name in enumerate(names)
        if name not in valid
    ]


def _joint_issues(src: YamlSource, cell: CellConfig, model: pin.Model) -> list[ConfigIssue]:
    joints, urdf = list(model.names)[1:], Path(cell.robot.urdf)
    issues = []
    for key in ("arm_joints", "finger_joints"):
        names = getattr(cell.robot, key)
        issues += _missing(src, key, names, joints, "joint", urdf)
        issues += [
            src.issue(
                ("robot", key, i),
                f"joint {name!r} of {urdf.name} has more than one "
                "coordinate; the engine drives one-coordinate joints "
                "(revolute arm joints, prismatic fingers)",
                rule="urdf.joint_type",
            )
            for i, name in enumerate(names)
            if name in joints and model.joints[model.getJointId(name)].nq != 1
        ]
    return issues


def _link_issues(src: YamlSource, cell: CellConfig, model: pin.Model) -> list[ConfigIssue]:
    links, urdf = link_names(model), Path(cell.robot.urdf)
    return [
        issue
        for key in ("hand_links", "pad_links")
        for issue in _missing(src, key, getattr(cell.robot, key), links, "link", urdf)
    ]


def _frame_issues(src: YamlSource, cell: CellConfig, model: pin.Model) -> list[ConfigIssue]:
    issues = []
    for key in ("grasp_frame", "camera_frame"):
        name = getattr(cell.robot, key)
        if not model.existFrame(name):
            message = (
                f"frame {name!r} is not in {Path(cell.robot.urdf).name}; "
                f"links: {_listing(link_names(model))}"
            )
            issues.append(src.issue(("robot", key), message, rule="urdf.missing_frame"))
    return issues


def _length_issues(src: YamlSource, cell: CellConfig) -> list[ConfigIssue]:
    arm = cell.robot.arm_joints
    return [
        src.issue(
            ("robot", key),
            f"has {len(values)} values but the cell's arm_joints name "
            f"{len(arm)} arm joints ({', '.join(arm)})",
            rule="cell.joint_count",
        )
        for key, values in (
            ("home", cell.robot.home),
            ("acceleration_limits", cell.robot.acceleration_limits),
        )
        if len(values) != len(arm)
    ]


def _home_issues(src: YamlSource, cell: CellConfig, model: pin.Model) -> list[ConfigIssue]:
    arm = tuple(cell.robot.arm_joints)
    index = joint_positions(model, arm)
    limits = enumerate(
        zip(arm, cell.robot.home, model.lowerPositionLimit[index], model.upperPositionLimit[index])
    )
    return [
        src.issue(
            ("robot", "home", i),
            f"{q:g} rad is outside {name}'s limits [{lo:.4g}, {hi:.4g}] rad",
            rule="cell.joint_limit",
        )
        for i, (name, q, lo, hi) in limits
        if not lo <= q <= hi
    ]


def robot_issues(src: YamlSource, cell: CellConfig, urdf: UrdfCheck) -> list[ConfigIssue]:
    """Every reason the cell's robot cannot be driven: its URDF's, then the cell's names, then home."""
    rejected = [src.issue(URDF_FIELD, p, rule="urdf.rejected") for p in urdf.problems]
    issues = rejected + urdf.located
    if urdf.model is None:
        return issues
    names = (
        _joint_issues(src, cell, urdf.model)
        + _link_issues(src, cell, urdf.model)
        + _frame_issues(src, cell, urdf.model)
    )
    lengths = _length_issues(src, cell)
    if names or lengths:
        return issues + names + lengths
    return issues + _home_issues(src, cell, urdf.model)
