"""What native code prints on file descriptor 2, caught instead of shown.

Pinocchio's URDF parser (urdfdom) writes its only useful words ("parent link [x] of joint [y]
not found") straight to the process' stderr and raises a bare "not a valid URDF model"; catching
the descriptor lets validation say why, without noise on the user's terminal.
"""

from __future__ import annotations

import os
import sys
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager


@contextmanager
def captured_stderr() -> Iterator[list[str]]:
    """Route descriptor 2 into a temporary file for the block; the yielded list gets its lines after."""
    lines: list[str] = []
    sys.stderr.flush()
    saved = os.dup(2)
    with tempfile.TemporaryFile() as sink:
        os.dup2(sink.fileno(), 2)
        try:
            yield lines
        finally:
            os.dup2(saved, 2)
            os.close(saved)
            sink.seek(0)
            lines.extend(sink.read().decode(errors="replace").splitlines())
