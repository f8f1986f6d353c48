"""Matrix products of many points, formed in row blocks small enough for one BLAS thread each.

Past a size OpenBLAS splits one product over its threads; on a machine whose other cores are busy
the split waits for them (a placement inspection took 4x as long under load, and as long as the
blocked one with BLAS held to one thread). Each row of a product comes from the same kernel
either way, so the blocks give the numbers the whole product gives (tests/execution/
test_row_blocks.py).
"""

from __future__ import annotations

import numpy as np

BLOCK_ROWS = 2048  # 2048 x 3 rows: below OpenBLAS's threading sizes for gemm and gemv


def matmul_rows(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a @ b for a (n, k) and b (k, m) or (k,), BLOCK_ROWS rows of a at a time."""
    if len(a) <= BLOCK_ROWS:
        return a @ b
    out = np.empty((len(a), *b.shape[1:]), dtype=np.result_type(a, b))
    for i in range(0, len(a), BLOCK_ROWS):
        np.matmul(a[i : i + BLOCK_ROWS], b, out=out[i : i + BLOCK_ROWS])
    return out
