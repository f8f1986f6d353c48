"""Whether a cell's robot is one the engine can drive: its URDF loaded exactly as `run` loads it.

The URDF goes through `Robot.load`, the very call `run` makes; what it cannot load, or loads
without the joints and frames the engine relies on (runner.robot: ARM_JOINTS, FINGER_JOINTS,
GRASP_FRAME) and the cell names (grasp_frame, camera_frame), becomes located issues: at the
cell's `robot` lines, and at the URDF's own line where one element is at fault.
"""

from __future__ import annotations

import difflib
from pathlib import Path
from typing import NamedTuple

from runner.config.captured_stderr import captured_stderr
from runner.config.cell import CellConfig
from runner.config.exceptions import ConfigIssue
from runner.config.urdf_source import UrdfLink, UrdfSource, UrdfSyntaxError, read_urdf
from runner.config.yaml_source import Position, YamlSource
from runner.exceptions import RobotModelError
from runner.robot import ARM_JOINTS, Robot, link_names

URDF_FIELD = ("robot", "urdf")


class UrdfCheck(NamedTuple):
    """One URDF loaded as `run` loads it: the robot, or why not."""

    robot: Robot | None
    problems: list[str]         # said at the cell's robot.urdf line
    located: list[ConfigIssue]  # said at the URDF's own lines


def _listing(names: list[str]) -> str:
    return ", ".join(names) or "(none)"


def _did_you_mean(name: str, valid: list[str]) -> str:
    close = difflib.get_close_matches(name, valid, n=1)
    return f" (did you mean {close[0]!r}?)" if close else ""


def _reference_issue(source: UrdfSource, joint: str, role: str, ref: UrdfLink | None,
                     at: Position) -> list[ConfigIssue]:
    links = [link.name for link in source.links]
    if ref is None:
        return [source.issue(at, f"joint {joint}", f"has no <{role}> link")]
    if ref.name in links:
        return []
    hint = _did_you_mean(ref.name, links)
    message = f"{role} link {ref.name!r} does not exist{hint}; links: {_listing(links)}"
    return [source.issue(ref.at, f"joint {joint}", message)]


def _duplicate_issues(source: UrdfSource) -> list[ConfigIssue]:
    issues, first = [], {}
    for kind, items in (("link", source.links), ("joint", source.joints)):
        for item in items:
            seen = first.setdefault((kind, item.name), item.at)
            if seen != item.at:
                message = f"defined twice; first at line {seen.line}"
                issues.append(source.issue(item.at, f"{kind} {item.name}", message))
    return issues


def structure_issues(source: UrdfSource) -> list[ConfigIssue]:
    """Joints that join links the URDF does not define, and names defined twice (Pinocchio's parser
    rejects both without saying where)."""
    issues = _duplicate_issues(source)
    for j in source.joints:
        issues += _reference_issue(source, j.name, "parent", j.parent, j.at)
        issues += _reference_issue(source, j.name, "child", j.child, j.at)
    return issues


def _gap_problems(exc: RobotModelError) -> list[str]:
    name, gaps = Path(exc.urdf).name, exc.gaps
    joints = (("arm joints", gaps.arm), ("finger joints", gaps.fingers))
    problems = [f"{name} lacks the {what} the engine drives: {_listing(missing)}; "
                f"its joints: {_listing(exc.joints)}" for what, missing in joints if missing]
    problems += [f"{name} lacks the frame {frame!r} the planner moves; links: {_listing(exc.links)}"
                 for frame in gaps.frames]
    if gaps.multi_coordinate:
        problems.append(f"joints {_listing(gaps.multi_coordinate)} of {name} have more than one "
                        "coordinate; the engine drives revolute arm joints and prismatic fingers")
    return problems


def _parser_reason(said: list[str], exc: Exception) -> str:
    """urdfdom's own words (its `Error:` lines) when it printed any, else the exception's."""
    words = [line.removeprefix("Error:").strip() for line in said if line.startswith("Error:")]
    return "; ".join(words) or str(exc)


def _load(path: Path) -> UrdfCheck:
    with captured_stderr() as said:
        try:
            return UrdfCheck(Robot.load(path), [], [])
        except RobotModelError as exc:
            return UrdfCheck(None, _gap_problems(exc), [])
        except (ValueError, RuntimeError) as exc:
            error = exc
    return UrdfCheck(None, [f"Pinocchio cannot load {path.name}: {_parser_reason(said, error)}"], [])


def check_urdf(path: Path) -> UrdfCheck:
    """Read `path` with locations, then load it with `Robot.load` when its structure is sound."""
    try:
        source = read_urdf(path)
    except UrdfSyntaxError as exc:
        return UrdfCheck(None, [f"{path.name} is not a URDF (see its errors)"],
                         [ConfigIssue(path, exc.at.line, exc.at.col, "", str(exc))])
    located = structure_issues(source)
    if located:
        return UrdfCheck(None, [f"{path.name} does not load (see its errors)"], located)
    return _load(path)


def _frame_issues(src: YamlSource, cell: CellConfig, robot: Robot) -> list[ConfigIssue]:
    issues = []
    for key in ("grasp_frame", "camera_frame"):
        name = getattr(cell.robot, key)
        if not robot.standard.existFrame(name):
            issues.append(src.issue(("robot", key), f"frame {name!r} is not in {robot.urdf.name}; "
                                                    f"links: {_listing(link_names(robot.standard))}"))
    return issues


def _home_issues(src: YamlSource, cell: CellConfig, robot: Robot) -> list[ConfigIssue]:
    home = cell.robot.home
    if len(home) != len(ARM_JOINTS):
        return [src.issue(("robot", "home"), f"has {len(home)} values but the engine drives "
                                             f"{len(ARM_JOINTS)} arm joints ({', '.join(ARM_JOINTS)})")]
    limits = enumerate(zip(ARM_JOINTS, home, robot.lower, robot.upper))
    return [src.issue(("robot", "home", i), f"{q:g} rad is outside {name}'s limits [{lo:.4g}, {hi:.4g}] rad")
            for i, (name, q, lo, hi) in limits if not lo <= q <= hi]


def robot_issues(src: YamlSource, cell: CellConfig, urdf: UrdfCheck) -> list[ConfigIssue]:
    """Every reason the cell's robot cannot be driven: its URDF's, then the cell's frames and home."""
    issues = [src.issue(URDF_FIELD, problem) for problem in urdf.problems] + urdf.located
    if urdf.robot is None:
        return issues
    return issues + _frame_issues(src, cell, urdf.robot) + _home_issues(src, cell, urdf.robot)
