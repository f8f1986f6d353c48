"""The root of every error shelfbot raises on purpose."""


class ShelfbotError(Exception):
    """Root exception: anything shelfbot raises deliberately derives from it."""
