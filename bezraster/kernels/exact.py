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
def _split_rows(pieces, rows, n, xa, ya, xb, yb, sign):
    """Pieces of a clipped edge (ya < yb) row by row."""
    row = math.floor(ya)
    y = ya
    x = xa
    while y < yb:
        y1 = min(row + 1.0, yb)
        x1 = xb if y1 >= yb else xa + (xb - xa) * ((y1 - ya) / (yb - ya))
        if y1 > y:
            n = _add_piece(pieces, rows, n, row, x, y, x1, y1, sign)
        y = y1
        x = x1
        row += 1.0
    return n


@kernel
def _edge_pieces(x0, y0, x1, y1, width, height, pieces, rows, n):
    """Clip an edge to the canvas rows and columns and add its pieces.

    Parts left of x = 0 move onto it (they still wind every pixel); parts
    right of the canvas wind no pixel of it and are dropped."""
    if y0 == y1:
        return n
    sign = 1.0
    if y0 > y1:
        x0, y0, x1, y1 = x1, y1, x0, y0
        sign = -1.0
    if y1 <= 0.0 or y0 >= height:
        return n
    if y0 < 0.0:
        x0 = x0 + (x1 - x0) * ((0.0 - y0) / (y1 - y0))
        y0 = 0.0
    if y1 > height:
        x1 = x0 + (x1 - x0) * ((height - y0) / (y1 - y0))
        y1 = height
    # Split where the edge crosses x = 0 and x = width.
    ys = np.array([y0, y1, y1, y1])
    count = 2
    for bound in (0.0, width):
        if (x0 - bound) * (x1 - bound) < 0.0:
            ys[count] = y0 + (y1 - y0) * ((bound - x0) / (x1 - x0))
            count += 1
    ys[:count].sort()
    for i in range(count - 1):
        ya, yb = ys[i], ys[i + 1]
        if yb <= ya:
            continue
        xa = x0 + (x1 - x0) * ((ya - y0) / (y1 - y0))
        xb = x0 + (x1 - x0) * ((yb - y0) / (y1 - y0))
        xm = 0.5 * (xa + xb)
        if xm >= width:
            continue
        if xm <= 0.0:
            xa = xb = 0.0
        n = _split_rows(pieces, rows, n, min(max(xa, 0.0), width), ya,
                        min(max(xb, 0.0), width), yb, sign)
    return n


@kernel
def _x_of(p, y):
    ya, yb = p[1], p[3]
    if yb <= ya:
        return p[0]
    return p[0] + (p[2] - p[0]) * ((y - ya) / (yb - ya))


@kernel
def _verdict(w, evenodd):
    if evenodd:
        return (int(w) & 1) == 1
    return w != 0.0


@kernel
def _row_cells(pieces, idx, row, width, evenodd, cells, n):
    """Exact cells of one row from its pieces (module notes).  Returns
    (cells, n): the buffer grows when the row needs more room."""
    k = idx.shape[0]
    events = np.empty(2 + 2 * k + k * (k - 1) // 2)
    e = 0
    events[0] = 0.0
    events[1] = 1.0
    e = 2
    for a in range(k):
        pa = pieces[idx[a]]
        events[e] = pa[1]
        events[e + 1] = pa[3]
        e += 2
        for b in range(a + 1, k):
            pb = pieces[idx[b]]
            lo = max(pa[1], pb[1])
            hi = min(pa[3], pb[3])
            if hi <= lo:
                continue
            da = _x_of(pa, lo) - _x_of(pb, lo)
            db = _x_of(pa, hi) - _x_of(pb, hi)
            if da * db < 0.0:  # they swap order: a crossing inside
                events[e] = lo + (hi - lo) * (da / (da - db))
                e += 1
    ev = np.sort(events[:e])
    # Room: a piece cut into sub-strips makes at most its columns plus one
    # cell per sub-strip.
    need = n + 16
    for a in range(k):
        p = pieces[idx[a]]
        need += int(abs(p[2] - p[0])) + 2 + e
    if need > cells.shape[0]:
        grown = np.empty((max(need, 2 * cells.shape[0]), 4))
        grown[:n] = cells[:n]
        cells = grown
    xs = np.empty((k, 3))
    for s in range(e - 1):
        y0 = ev[s]
        y1 = ev[s + 1]
        if y1 - y0 <= 1e-12:
            continue
        ym = 0.5 * (y0 + y1)
        m = 0
        for a in range(k):
            p = pieces[idx[a]]
            if p[1] <= ym <= p[3] and p[3] > p[1]:
                xs[m, 0] = _x_of(p, ym)
                xs[m, 1] = a
                xs[m, 2] = p[4]
                m += 1
        if m == 0:
            continue
        order = np.argsort(xs[:m, 0])
        w = 0.0
        for t in range(m):
            a = int(xs[order[t], 1])
            w_new = w + xs[order[t], 2]
            inside = _verdict(w, evenodd)
            if inside != _verdict(w_new, evenodd):
                p = pieces[idx[a]]
                sign = -1.0 if inside else 1.0
                n = _row_piece(_x_of(p, y0), y0, _x_of(p, y1), y1, row, sign, width, cells, n)
            w = w_new
    return cells, n


@kernel
def exact_cells(verts, starts, width, height, evenodd):
    """Cells (col, row, cover, area) of the region closed polylines fill
    under the rule, exact where pieces overlap (module notes), and True;
    or no cells and False when a row holds more than MAX_ROW_PIECES pieces
    (the caller keeps plain accumulation then)."""
    size = 64
    for c in range(starts.shape[0] - 1):
        for i in range(starts[c], starts[c + 1]):
            j = i + 1 if i + 1 < starts[c + 1] else starts[c]
            size += 3 * (int(abs(verts[j, 1] - verts[i, 1])) + 3)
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
                             height, pieces, rows, n)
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
    for r in range(r1 - r0 + 1):
        if count[r + 1] - count[r] > MAX_ROW_PIECES:
            return np.empty((0, 4)), False
    cells = np.empty((4 * n + 64, 4))
    m = 0
    for r in range(r1 - r0 + 1):
        idx = order[count[r]:count[r + 1]]
        if idx.shape[0] == 0:
            continue
        cells, m = _row_cells(pieces, idx, float(r0 + r), width, evenodd, cells, m)
    return cells[:m], True
