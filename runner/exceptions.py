"""The root of every error shelfbot raises on purpose."""


class ShelfbotError(Exception):
    """Root exception: anything shelfbot raises deliberately derives from it."""


class OutputFolderError(ShelfbotError):
    """The folder that receives the run folders cannot be created or written; `why` says why."""

    def __init__(self, path: object, why: str) -> None:
        self.path = path
        self.why = why
        super().__init__(f"output folder {path}: {why}; choose another with --out DIR")
