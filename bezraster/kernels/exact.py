"""Exact coverage where parts of a path overlap: cells of the filled region.

Area accumulation (scan.py) sums each edge's signed area and applies the
fill rule to the sum, which is the exact coverage only where the winding
number within a pixel takes one nonzero value.  Where two parts of a path
overlap inside a pixel (a stroke's subpaths meeting, a retraced segment, a
loop crossing itself) the areas add instead of uniting.

This kernel computes the filled region itself, row by row.  A row's edge
pieces are cut into sub-strips at every piece end and every crossing of
two pieces; inside a sub-strip no two pieces cross, so sorted by x they
split it into trapezoids of constant winding.  Walking them left to right,
a piece is a boundary of the filled region exactly where the fill rule's
verdict changes across it, and only those pieces are emitted, as cells of
unit winding (+1 entering the region, -1 leaving it).  The usual sweep of
those cells is then the exact area of the region in each pixel.

It costs O(k^2) per row of k pieces (the crossing search), so the
pipelines use it only for paths found to overlap (fill.resolved_spans),
and a path with a row of more than MAX_ROW_PIECES pieces keeps plain
accumulation.
"""

from __future__ import annotations

import math

import numpy as np

from ._jit import kernel
from .scan import _row_piece

#: A path with a row of more pieces than this is accumulated as usual (the
#: crossing search would cost k^2).
MAX_ROW_PIECES = 400


@kernel(inline=True)
def _add_piece(pieces, rows, n, row, xa, ya, xb, yb, sign):
    if n < pieces.shape[0]:
        pieces[n, 0] = xa
        pieces[n, 1] = ya - row
        pieces[n, 2] = xb
        pieces[n, 3] = yb - row
        pieces[n, 4] = sign
        rows[n] = row
    return n + 1


@kernel
def _split_rows(pieces, rows, n, xa, ya, xb, yb, sign, first_row, rows_wanted):
    """Pieces of a clipped edge (ya < yb), row by row, in the wanted rows."""
    row = max(math.floor(ya), float(first_row))
    last = min(math.ceil(yb), float(first_row + rows_wanted.shape[0]))
    while row < last:
        y = max(ya, row)
        y1 = min(row + 1.0, yb)
        if y1 > y and rows_wanted[int(row) - first_row]:
            x = xa + (xb - xa) * ((y - ya) / (yb - ya))
            x1 = xa + (xb - xa) * ((y1 - ya) / (yb - ya))
            n = _add_piece(pieces, rows, n, row, x, y, x1, y1, sign)
        row += 1.0
    return n


@kernel
def _edge_pieces(x0, y0, x1, y1, width, height, pieces, rows, n, first_row, rows_wanted):
    """Clip an edge to the canvas rows and columns and add its pieces.

    Parts left of x = 0 move onto it (they still wind every pixel); parts
    right of the canvas wind no pixel of it and are dropped."""
    if y0 == y1:
        return n
    sign = 1.0
    if y0 > y1:
        x0, y0, x1, y1 = x1, y1, x0, y0
        sign = -1.0
    lo = max(0.0, float(first_row))
    hi = min(height, float(first_row + rows_wanted.shape[0]))
    if y1 <= lo or y0 >= hi:
        return n
    if y0 < lo:
        x0 = x0 + (x1 - x0) * ((lo - y0) / (y1 - y0))
        y0 = lo
    if y1 > hi:
        x1 = x0 + (x1 - x0) * ((hi - y0) / (y1 - y0))
        y1 = hi
    if y1 <= y0:
        return n
    # Cut where the edge crosses x = 0 and x = width: at most three parts.
    ca = y1
    cb = y1
    if (x0 - 0.0) * (x1 - 0.0) < 0.0:
        ca = y0 + (y1 - y0) * ((0.0 - x0) / (x1 - x0))
    if (x0 - width) * (x1 - width) < 0.0:
        cb = y0 + (y1 - y0) * ((width - x0) / (x1 - x0))
    if cb < ca:
        ca, cb = cb, ca
    ya = y0
    for yb in (ca, cb, y1):
        if yb <= ya:
            continue
        xa = x0 + (x1 - x0) * ((ya - y0) / (y1 - y0))
        xb = x0 + (x1 - x0) * ((yb - y0) / (y1 - y0))
        xm = 0.5 * (xa + xb)
        if xm < width:
            if xm <= 0.0:
                xa = xb = 0.0
            n = _split_rows(pieces, rows, n, min(max(xa, 0.0), width), ya,
                            min(max(xb, 0.0), width), yb, sign, first_row, rows_wanted)
        ya = yb
    return n


@kernel(inline=True)
def _x_at(pieces, p, y):
    """x of piece p at row-local height y."""
    ya, yb = pieces[p, 1], pieces[p, 3]
    if yb <= ya:
        return pieces[p, 0]
    return pieces[p, 0] + (pieces[p, 2] - pieces[p, 0]) * ((y - ya) / (yb - ya))


@kernel
def _verdict(w, evenodd):
    if evenodd:
        return (int(w) & 1) == 1
    return w != 0.0


@kernel(inline=True)
def _insertion_sort(keys, values, m):
    """Sort keys[:m] ascending, carrying values[:m] (rows here hold few)."""
    for i in range(1, m):
        k = keys[i]
        v = values[i]
        j = i - 1
        while j >= 0 and keys[j] > k:
            keys[j + 1] = keys[j]
            values[j + 1] = values[j]
            j -= 1
        keys[j + 1] = k
        values[j + 1] = v


@kernel
def _row_cells(pieces, idx, row, width, evenodd, cells, n, events, xs, ids):
    """Exact cells of one row from its pieces (module notes), using the
    work buffers events, xs, ids.  Returns (cells, n): the cell buffer
    grows when the row needs more room."""
    k = idx.shape[0]
    events[0] = 0.0
    events[1] = 1.0
    e = 2
    for a in range(k):
        pa = idx[a]
        events[e] = pieces[pa, 1]
        events[e + 1] = pieces[pa, 3]
        e += 2
        for b in range(a + 1, k):
            pb = idx[b]
            lo = max(pieces[pa, 1], pieces[pb, 1])
            hi = min(pieces[pa, 3], pieces[pb, 3])
            if hi <= lo:
                continue
            da = _x_at(pieces, pa, lo) - _x_at(pieces, pb, lo)
            db = _x_at(pieces, pa, hi) - _x_at(pieces, pb, hi)
            if da * db < 0.0 and e < events.shape[0]:  # they swap order: a crossing
                events[e] = lo + (hi - lo) * (da / (da - db))
                e += 1
    _insertion_sort(events, ids, e)  # ids only rides along here
    # Room: a piece cut into sub-strips makes at most its columns plus one
    # cell per sub-strip.
    need = n + 16
    for a in range(k):
        need += int(abs(pieces[idx[a], 2] - pieces[idx[a], 0])) + 2 + e
    if need > cells.shape[0]:
        grown = np.empty((max(need, 2 * cells.shape[0]), 4))
        grown[:n] = cells[:n]
        cells = grown
    for s in range(e - 1):
        y0 = events[s]
        y1 = events[s + 1]
        if y1 - y0 <= 1e-12:
            continue
        ym = 0.5 * (y0 + y1)
        m = 0
        for a in range(k):
            p = idx[a]
            if pieces[p, 1] <= ym <= pieces[p, 3] and pieces[p, 3] > pieces[p, 1]:
                xs[m] = _x_at(pieces, p, ym)
                ids[m] = p
                m += 1
        _insertion_sort(xs, ids, m)
        w = 0.0
        for t in range(m):
            p = ids[t]
            w_new = w + pieces[p, 4]
            inside = _verdict(w, evenodd)
            if inside != _verdict(w_new, evenodd):
                sign = -1.0 if inside else 1.0
                n = _row_piece(_x_at(pieces, p, y0), y0, _x_at(pieces, p, y1), y1, row, sign,
                               width, cells, n)
            w = w_new
    return cells, n


@kernel
def exact_cells(verts, starts, width, height, evenodd, first_row, rows_wanted):
    """Cells (col, row, cover, area) of the region closed polylines fill
    under the rule, exact where pieces overlap (module notes), and True;
    or no cells and False when a row holds more than MAX_ROW_PIECES pieces
    (the caller keeps plain accumulation then).  Only the rows r with
    rows_wanted[r - first_row] are cut; the others are left out."""
    size = 64
    lo = float(first_row)
    hi = float(first_row + rows_wanted.shape[0])
    for c in range(starts.shape[0] - 1):
        for i in range(starts[c], starts[c + 1]):
            j = i + 1 if i + 1 < starts[c + 1] else starts[c]
            top = max(min(verts[i, 1], verts[j, 1]), lo)
            bottom = min(max(verts[i, 1], verts[j, 1]), hi)
            if bottom >= top:
                size += 3 * (int(bottom - top) + 3)
    pieces = np.empty((size, 5))
    rows = np.empty(size, dtype=np.int64)
    n = 0
    for c in range(starts.shape[0] - 1):
        a = starts[c]
        b = starts[c + 1]
        if b - a < 2:
            continue
        for i in range(a, b):
            j = i + 1 if i + 1 < b else a
            n = _edge_pieces(verts[i, 0], verts[i, 1], verts[j, 0], verts[j, 1], width,
                             height, pieces, rows, n, first_row, rows_wanted)
    n = min(n, size)
    # Pieces by row (a counting sort), then each row on its own.
    if n == 0:
        return np.empty((0, 4)), True
    r0 = rows[:n].min()
    r1 = rows[:n].max()
    count = np.zeros(r1 - r0 + 2, dtype=np.int64)
    for i in range(n):
        count[rows[i] - r0 + 1] += 1
    for r in range(r1 - r0 + 1):
        count[r + 1] += count[r]
    fill = count[:-1].copy()
    order = np.empty(n, dtype=np.int64)
    for i in range(n):
        r = rows[i] - r0
        order[fill[r]] = i
        fill[r] += 1
    kmax = 0
    for r in range(r1 - r0 + 1):
        if not _wanted(r0 + r, first_row, rows_wanted):
            continue
        k = count[r + 1] - count[r]
        if k > MAX_ROW_PIECES:
            return np.empty((0, 4)), False
        kmax = max(kmax, k)
    events = np.empty(2 + 2 * kmax + kmax * (kmax - 1) // 2)
    xs = np.empty(kmax + 1)
    ids = np.empty(events.shape[0], dtype=np.int64)
    cells = np.empty((4 * n + 64, 4))
    m = 0
    for r in range(r1 - r0 + 1):
        idx = order[count[r]:count[r + 1]]
        if idx.shape[0] == 0 or not _wanted(r0 + r, first_row, rows_wanted):
            continue
        cells, m = _row_cells(pieces, idx, float(r0 + r), width, evenodd, cells, m, events,
                              xs, ids)
    return cells[:m], True


@kernel(inline=True)
def _wanted(row, first_row, rows_wanted):
    i = row - first_row
    return 0 <= i < rows_wanted.shape[0] and rows_wanted[i]
