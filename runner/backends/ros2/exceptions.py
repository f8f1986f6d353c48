"""Errors of the ros2 backend (`runner.api.exceptions.BackendError`s; a bag's a ShelfbotError),
each carrying what failed."""

from __future__ import annotations

from runner.api.exceptions import (
    BackendConnectionError,
    BackendError,
    CommandError,
    ShelfbotError,
)


class StreamsMissingError(BackendConnectionError):
    """connect() heard nothing on some input streams within its timeout; names them, the domain."""

    def __init__(self, missing: list[str], domain_id: int, timeout: float) -> None:
        super().__init__(
            "ros2",
            f"no data on {', '.join(missing)} within {timeout:g} s on DDS domain {domain_id} "
            "(is the driver running, e.g. `shelfbot ros2 sim-driver CELL`?)",
        )
        self.missing, self.domain_id, self.timeout = missing, domain_id, timeout


class JointStateMismatchError(BackendError):
    """A joint state lacks joints of the cell; names them and the joints it has."""

    def __init__(self, topic: str, missing: list[str], have: list[str]) -> None:
        super().__init__(f"{topic}: no joint(s) {missing}; the message names {have}")
        self.topic, self.missing, self.have = topic, missing, have


class StaleFrameError(BackendError):
    """No camera frame stamped after the request arrived within `timeout` [s]; names the topic."""

    def __init__(self, topic: str, timeout: float) -> None:
        super().__init__(f"{topic}: no new frame within {timeout:g} s")
        self.topic, self.timeout = topic, timeout


class LimitError(CommandError):
    """A command outside the cell's limits was refused before it was sent; carries the values."""

    def __init__(self, what: str, value: object, limit: object) -> None:
        super().__init__(f"{what} outside the limit {limit}; not sent", value)
        self.what, self.value, self.limit = what, value, limit


class DomainIdError(BackendConnectionError):
    """ROS_DOMAIN_ID (or --domain-id) is no DDS domain id 0..232; carries the text."""

    def __init__(self, text: str) -> None:
        super().__init__("ros2", f"domain id {text!r} is not a whole number 0..232")
        self.text = text


class BagError(ShelfbotError):
    """A bag that cannot be read or converted; names its path and why."""

    def __init__(self, path: object, why: str) -> None:
        super().__init__(f"{path}: {why}")
        self.path, self.why = path, why
