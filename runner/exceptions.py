"""The root of every error shelfbot raises on purpose."""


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
