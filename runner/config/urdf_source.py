"""A URDF as written: its links and joints with the line and column of each, for located errors.

Pinocchio's parser says only that a file "does not contain a valid URDF model"; this reader
keeps where every `<link>`, `<joint>`, `<parent>` and `<child>` stands so that validation can
point at the offending element itself. ElementTree drops line numbers, so it reads with expat.
"""

from __future__ import annotations

from pathlib import Path
from typing import NamedTuple
from xml.parsers import expat

from runner.config.exceptions import ConfigIssue
from runner.config.yaml_source import Position


class UrdfLink(NamedTuple):
    """A link, or a joint's reference to one (its parent or child), and where it is written."""

    name: str
    at: Position


class UrdfJoint(NamedTuple):
    """One `<joint>` of the robot: its name, type, and the links it joins, each located."""

    name: str
    type: str
    at: Position
    parent: UrdfLink | None
    child: UrdfLink | None


class UrdfSource(NamedTuple):
    """The robot's links and joints in file order."""

    path: Path
    links: list[UrdfLink]
    joints: list[UrdfJoint]

    def issue(self, at: Position, field: str, message: str, rule: str) -> ConfigIssue:
        """A ConfigIssue of code `rule` at `at` in this URDF."""
        return ConfigIssue(self.path, at.line, at.col, field, message, rule)


class UrdfSyntaxError(ValueError):
    """The URDF is not well-formed XML, or its root is not `<robot>`."""

    def __init__(self, path: Path, at: Position, message: str) -> None:
        self.path, self.at = path, at
        super().__init__(message)


class _Reader:
    """Expat callbacks collecting the direct children of `<robot>` and their link references."""

    def __init__(self, path: Path, parser: expat.XMLParserType) -> None:
        self.path, self.parser = path, parser
        self.depth = 0
        self.in_joint = False
        self.links: list[UrdfLink] = []
        self.joints: list[dict] = []

    def here(self) -> Position:
        return Position(self.parser.CurrentLineNumber, self.parser.CurrentColumnNumber + 1)

    def start(self, tag: str, attrs: dict[str, str]) -> None:
        self.depth += 1
        if self.depth == 1 and tag != "robot":
            raise UrdfSyntaxError(
                self.path, self.here(), f"root element is <{tag}>, expected <robot>"
            )
        if self.depth == 2 and tag == "link":
            self.links.append(UrdfLink(attrs.get("name", ""), self.here()))
        elif self.depth == 2 and tag == "joint":
            self.in_joint = True
            self.joints.append(
                {
                    "name": attrs.get("name", ""),
                    "type": attrs.get("type", ""),
                    "at": self.here(),
                    "parent": None,
                    "child": None,
                }
            )
        elif self.depth == 3 and tag in ("parent", "child") and self.in_joint:
            self.joints[-1][tag] = UrdfLink(attrs.get("link", ""), self.here())

    def end(self, tag: str) -> None:
        if self.depth == 2:
            self.in_joint = False
        self.depth -= 1


def read_urdf(path: Path) -> UrdfSource:
    """Parse `path`; UrdfSyntaxError says where it is not a well-formed `<robot>`."""
    parser = expat.ParserCreate()
    reader = _Reader(path, parser)
    parser.StartElementHandler = reader.start
    parser.EndElementHandler = reader.end
    try:
        parser.Parse(path.read_bytes(), True)
    except OSError as exc:
        raise UrdfSyntaxError(path, Position(1, 1), f"cannot read file: {exc}") from None
    except expat.ExpatError as exc:
        message = expat.errors.messages[exc.code]
        at = Position(exc.lineno, exc.offset + 1)
        raise UrdfSyntaxError(path, at, f"not well-formed XML: {message}") from None
    joints = [
        UrdfJoint(j["name"], j["type"], j["at"], j["parent"], j["child"]) for j in reader.joints
    ]
    return UrdfSource(path, reader.links, joints)
