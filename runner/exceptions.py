"""The root of every error shelfbot raises on purpose, and the plugin registries' errors."""

from collections.abc import Iterable


class ShelfbotError(Exception):
    """Root exception: anything shelfbot raises deliberately derives from it."""


class RobotModelError(ShelfbotError):
    """A URDF loads, but lacks joints or frames the engine drives; carries every gap and what is there."""

    def __init__(self, urdf, gaps, joints: list[str], links: list[str]) -> None:
        self.urdf, self.gaps, self.joints, self.links = urdf, gaps, joints, links
        missing = [*gaps.arm, *gaps.fingers, *gaps.frames, *gaps.multi_coordinate]
        super().__init__(
            f"{urdf}: the engine needs {', '.join(missing)}; joints there: {', '.join(joints)}"
        )


class OutputFolderError(ShelfbotError):
    """The folder that receives the run folders cannot be created or written; `why` says why."""

    def __init__(self, path: object, why: str) -> None:
        self.path = path
        self.why = why
        super().__init__(f"output folder {path}: {why}; choose another with --out DIR")


class FileWriteError(ShelfbotError):
    """A result file could not be written (disk full, quota); nothing half-written is left."""

    def __init__(self, path: object, why: str) -> None:
        self.path = path
        self.why = why
        super().__init__(f"cannot write {path}: {why}")


class RunFolderError(ShelfbotError):
    """A run folder (or a file in it) that cannot be read for a report; `why` says why."""

    def __init__(self, path: object, why: str) -> None:
        self.path = path
        self.why = why
        super().__init__(f"{path}: {why}")


class RegistryError(ShelfbotError):
    """A plugin (a skill; `what` says which kind) is malformed or clashes with another one."""

    def __init__(self, message: str, *, skill: str, origin: str, what: str = "skill") -> None:
        super().__init__(f"{what} {skill!r} from {origin}: {message}")
        self.skill = skill
        self.origin = origin


class UnknownNameError(ShelfbotError):
    """A name nobody registered (`what`: the kind of plugin); lists the registered ones."""

    what = "plugin"

    def __init__(self, name: str, valid: Iterable[str]) -> None:
        self.name = name
        self.valid = sorted(valid)
        super().__init__(
            f"unknown {self.what} {name!r}; registered {self.what}s: {', '.join(self.valid)}"
        )


class UnknownSkillError(UnknownNameError):
    """A pipeline names a skill nobody registered."""

    what = "skill"


class WrongRoleError(ShelfbotError):
    """A skill asked for in a role it does not play (a pipeline stage that is a tool, say);
    lists the skills that play it."""

    def __init__(self, name: str, role: str, actual: str, valid: Iterable[str]) -> None:
        self.name, self.role, self.actual, self.valid = name, role, actual, sorted(valid)
        super().__init__(
            f"skill {name!r} is a {actual} skill, not a {role} one; {role} skills: "
            f"{', '.join(self.valid) or '(none)'}"
        )


class RoleNotUniqueError(ShelfbotError):
    """No skill, or several, play a role the runner needs one of; lists them."""

    def __init__(self, role: str, valid: Iterable[str]) -> None:
        self.role, self.valid = role, sorted(valid)
        found = ", ".join(self.valid) or "none"
        super().__init__(
            f"{len(self.valid)} {role} skills registered ({found}); need one, or one named"
        )
