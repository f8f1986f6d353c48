"""Interruption: SIGINT (Ctrl-C) and SIGTERM (`kill`, `docker stop`, a CI timeout) alike.

Both are raised as a KeyboardInterrupt in the main thread, so every `finally` runs and a run's
report and recording are written whole. While they are being written, signals are held back
(`deferred`), so a second signal cannot cut a file in half.
"""

from __future__ import annotations

import signal
import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass

SIGNALS = (signal.SIGINT, signal.SIGTERM)


class Interrupted(KeyboardInterrupt):
    """A termination signal, raised where the main thread was; `signum` says which."""

    def __init__(self, signum: int) -> None:
        super().__init__(signal.Signals(signum).name)
        self.signum = signum


def signal_name(interruption: BaseException) -> str:
    """The signal behind a KeyboardInterrupt: its own, else Ctrl-C's SIGINT (Python's default)."""
    return signal.Signals(getattr(interruption, "signum", signal.SIGINT)).name


def exit_code(name: str) -> int:
    """The shell's convention for a process ended by a signal: 128 + its number (130, 143)."""
    return 128 + signal.Signals[name].value


def _raise(signum: int, _frame: object) -> None:
    raise Interrupted(signum)


def install() -> None:
    """From now on SIGINT and SIGTERM raise Interrupted in the main thread."""
    for number in SIGNALS:
        signal.signal(number, _raise)


def hold() -> Held:
    """Until `arm()`, SIGINT and SIGTERM are remembered, not raised (the command's start-up).

    A run cannot write a report before its run folder exists: a signal that arrives while the
    command imports, loads its configuration and makes that folder waits for `arm()` there.
    """
    held = Held()
    for number in SIGNALS:
        signal.signal(number, held.hold)
    return held


def arm() -> None:
    """End `hold()`: signals raise from now on, and one that arrived meanwhile raises at once.

    Does nothing where `hold()` is not in force (a library caller keeps its own handlers).
    """
    held = getattr(signal.getsignal(signal.SIGINT), "__self__", None)
    if not isinstance(held, Held):
        return
    install()
    if held.signal is not None:
        raise Interrupted(signal.Signals[held.signal].value)


def ignore_late() -> None:
    """Once the command has ended: SIGINT and SIGTERM change nothing any more.

    At shutdown Python puts its handlers back to the default action, so a second signal that
    arrives while the interpreter and its native libraries wind down (after the report and the
    recording are written) would kill the process and replace its exit code with -15 or -2.
    SIGKILL still ends a shutdown that hangs.
    """
    for number in SIGNALS:
        signal.signal(number, signal.SIG_IGN)


def worker_init() -> None:
    """In a planning worker: Ctrl-C is the parent's to handle (no traceback), SIGTERM ends it."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)


@dataclass
class Held:
    """The first signal that arrived while signals were deferred (its name), if any."""

    signal: str | None = None

    def hold(self, signum: int, _frame: object) -> None:
        """Signal handler: remember the signal instead of raising it."""
        self.signal = self.signal or signal.Signals(signum).name


@contextmanager
def deferred() -> Iterator[Held]:
    """Hold SIGINT and SIGTERM back inside the block; the caller reads which arrived from `Held`."""
    held = Held()
    if threading.current_thread() is not threading.main_thread():  # signals go to the main one
        yield held
        return
    previous = [signal.signal(number, held.hold) for number in SIGNALS]
    try:
        yield held
    finally:
        for number, handler in zip(SIGNALS, previous):
            signal.signal(number, signal.SIG_DFL if handler is None else handler)


def run_then_finish(
    work: Callable[[], str | None], finish: Callable[[str | None], None]
) -> str | None:
    """work(), which a signal may cut short, then finish(signal) whole with signals held back.

    work returns the name of a signal it stopped at itself (or None); the result is the first
    signal that interrupted work or arrived while finish ran (None: neither happened).
    """
    name = None
    try:
        name = work()
    except KeyboardInterrupt as interruption:
        name = signal_name(interruption)
    finally:
        with deferred() as held:
            finish(name)
    return name or held.signal
