"""The objects alive when an execution starts, kept out of the garbage collector's full passes.

The models, plans, collision worlds and the MuJoCo scene built before the first job live until
the run ends, yet every full collection during the run walks them again: on the shipped task two
such passes cost ~0.3 s, a fifth of that with them frozen (gc.freeze). Nothing is collected
differently for the objects the run creates, and they are handed back (gc.unfreeze) at the end.
"""

from __future__ import annotations

import gc
from collections.abc import Iterator
from contextlib import contextmanager


@contextmanager
def frozen_heap() -> Iterator[None]:
    """Freeze the objects alive now for the block; leave alone a heap someone else froze."""
    if gc.get_freeze_count() > 0:
        yield
        return
    gc.freeze()
    try:
        yield
    finally:
        gc.unfreeze()
