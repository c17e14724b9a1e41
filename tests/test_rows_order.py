"""kernels/exact.py's _rows_order against a plain stable sort, on tables of
entries with short rows (sorted by insertion) and long ones (merge sorted),
ties, and xmin off either side of the canvas."""

from __future__ import annotations

import numpy as np
import pytest

from bezraster.kernels.exact import _INSERTION_MAX, _rows_order

pytestmark = pytest.mark.kernels

WIDTH = 20.0


def _reference(entries, width):
    keep = [i for i in range(entries.shape[0]) if min(max(entries[i, 1], 0.0), width) < width]
    # Stable: ties of (row, xmin) stay in entry order.
    return sorted(keep, key=lambda i: (entries[i, 0], entries[i, 1]))


@pytest.mark.parametrize("seed", range(12))
def test_order_matches_a_stable_sort(seed):
    rng = np.random.default_rng(seed)
    rows = int(rng.integers(1, 6))
    n = int(rng.integers(0, 4 * _INSERTION_MAX))
    entries = np.zeros((n, 7))
    entries[:, 0] = rng.integers(3, 3 + rows, n)
    # Few distinct xmin values, so that ties are common; some off the canvas.
    entries[:, 1] = rng.integers(-6, 26, n) * 0.5
    order, row_start, r0 = _rows_order(entries, WIDTH)
    expected = _reference(entries, WIDTH)
    assert order.tolist() == expected
    if expected:
        assert r0 == int(entries[expected[0], 0])
        for r in range(row_start.shape[0] - 1):
            for i in range(row_start[r], row_start[r + 1]):
                assert entries[order[i], 0] == r0 + r
        assert row_start[-1] == len(expected)


def test_a_long_row_is_merge_sorted():
    n = 3 * _INSERTION_MAX
    entries = np.zeros((n, 7))
    entries[:, 1] = (np.arange(n) * 7) % 11  # ties, out of order
    order, _, _ = _rows_order(entries, WIDTH)
    assert order.tolist() == _reference(entries, WIDTH)
