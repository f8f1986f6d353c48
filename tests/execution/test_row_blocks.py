"""Products in row blocks give the numbers of the whole product, bit for bit."""

from __future__ import annotations

import numpy as np

from runner.execution.row_blocks import BLOCK_ROWS, matmul_rows


def test_blocked_products_are_the_whole_products_bit_for_bit() -> None:
    rng = np.random.default_rng(2)
    T = np.eye(4)
    T[:3, :3] = np.linalg.qr(rng.standard_normal((3, 3)))[0]
    for n in (5, BLOCK_ROWS, 3 * BLOCK_ROWS + 17, 76800):
        points = rng.standard_normal((n, 3)) * 0.4 + [0.6, -0.2, 0.9]
        for b in (T[:3, :3], T[:3, :3].T, T[:3, 2], np.ascontiguousarray(T[:3, 1])):
            assert matmul_rows(points, b).tobytes() == (points @ b).tobytes()
