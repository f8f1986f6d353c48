"""An execution freezes the heap it starts with and hands it back, unless someone else froze it."""

from __future__ import annotations

import gc

from runner.execution.heap_freeze import frozen_heap


def test_the_heap_is_frozen_for_the_block_and_handed_back_after_it() -> None:
    assert gc.get_freeze_count() == 0
    with frozen_heap():
        assert gc.get_freeze_count() > 0
    assert gc.get_freeze_count() == 0


def test_a_heap_frozen_before_stays_frozen_after() -> None:
    gc.freeze()
    try:
        frozen = gc.get_freeze_count()
        with frozen_heap():
            pass
        assert gc.get_freeze_count() == frozen
    finally:
        gc.unfreeze()
