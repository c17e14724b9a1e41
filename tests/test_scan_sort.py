"""scan.cells_by_row: the one stable (row, column) order.

The sweep adds a pixel's cells in this order, so any sort that replaces
the two counting sorts must give exactly numpy's stable lexicographic
order (ties in the original order), or pixels change in the last bits.
(An insertion sort of short rows was tried: slower on scene a's cells,
docs/measurements.md; an unstable one fails these tests.)
"""

from __future__ import annotations

import numpy as np
import pytest

from bezraster.kernels import scan

pytestmark = pytest.mark.kernels


def _cells(rng, n, rows, cols, r0=0, c0=0):
    cells = np.zeros((n, 4))
    cells[:, 0] = c0 + rng.integers(0, cols, n)
    cells[:, 1] = r0 + rng.integers(0, rows, n)
    cells[:, 2:] = rng.normal(size=(n, 2))
    return cells


def _expected(cells):
    order = np.lexsort((cells[:, 0], cells[:, 1]))  # stable: ties keep index order
    rows = cells[:, 1].astype(np.int64)
    r0 = rows.min()
    counts = np.bincount(rows - r0, minlength=rows.max() - r0 + 1)
    return order, np.concatenate([[0], np.cumsum(counts)]), r0


@pytest.mark.parametrize("n, rows, cols", [
    (1, 1, 1), (7, 3, 2), (200, 60, 9),  # short rows, many ties
    (400, 200, 500),                     # short rows, wide
    (3000, 20, 40),                      # rows of ~150 cells
    (2000, 1, 3),                        # one row of 2000, three columns
])
@pytest.mark.parametrize("seed", [1, 2])
def test_order_is_the_stable_row_column_order(n, rows, cols, seed):
    cells = _cells(np.random.default_rng(seed), n, rows, cols, r0=5 * seed, c0=3)
    order, row_start, first_row = scan.cells_by_row(cells)
    want, want_start, want_first = _expected(cells)
    assert first_row == want_first
    np.testing.assert_array_equal(row_start, want_start)
    np.testing.assert_array_equal(order, want)


def test_a_row_in_reverse_column_order_with_ties():
    # Columns in reverse, with ties that must keep their order.
    cols = np.repeat(np.arange(20, 0, -1), 2)
    cells = np.zeros((cols.size, 4))
    cells[:, 0] = cols
    cells[:, 1] = 4
    cells[:, 2] = np.arange(cols.size)
    order, row_start, first_row = scan.cells_by_row(cells)
    np.testing.assert_array_equal(order, _expected(cells)[0])
    assert first_row == 4 and list(row_start) == [0, cols.size]
