"""A cheap proof that a path's accumulated coverage is already exact.

kernels/exact.py finds where area accumulation may be wrong (a pixel whose
winding numbers take three or more values, or +1 and -1) and corrects it;
its detection (chains, entries, a sort by row, groups) costs most of a
small glyph's fill even when nothing needs correcting.  ``no_overlap``
decides, in one walk over the edges and a stamp per pixel of each run, that
nothing does; when it cannot, the fill runs exact.py's pass as before.  It
never changes a pixel: where it says yes, every group exact.py forms is one
it clears (one run; a U of two separated arms; two separated runs meeting
in a pixel: its cases 2, 3 and 5), so that pass would add no correction.

Runs
----
Cut each contour (after scan.py's clipping: left parts moved onto x = 0)
at its *break points*, the points where it meets a row boundary y = k.  A
*run* is the open arc between two consecutive break points: it lies in one
row's open strip, it is connected, and its two ends lie on the strip's
boundary (a contour that never meets a row boundary is refused).  Each
run is made of *parts*, its maximal pieces going one way in y (a horizontal
edge belongs to the part before it).  At a height y in the row that is not
a vertex's nor a horizontal edge's, a run crosses the line y a net number
of times fixed by its ends alone (+-1 from top to bottom, 0 when both are
on one side).  Only two kinds of run are accepted:

* monotone (one part, sign s): it runs from top to bottom or back, so it
  crosses every such line once, with sign s;
* a U (two parts whose x ranges meet at most in a point, or that are two
  straight pieces from one vertex, which meet nowhere else): both ends are
  on one side, so at every height it crosses twice or never, and the two
  parts never change places: the left part's crossing (sign s) is left of
  the right part's (-s).  (Sharp corners of polygons are straight Us, the
  rounded ends of a glyph's strokes separated ones.)

Why the columns prove it
------------------------
Give each run the pixel columns floor(x) of its x range (clamped to the
canvas): every point of the run inside the strip lies in the closure of
those columns.  Take pixel column c of row r and the runs T whose columns
include c.  Every other run lies wholly left (x <= c) or wholly right
(x >= c + 1) of the pixel: the strip is exactly one pixel high, so a run
reaching both sides would pass through the pixel.  The winding number at a
point z of the pixel, at such a height y, is the signed count of
crossings of the leftward ray: runs wholly left add their net count (fixed,
above), runs wholly right nothing, so w(z) = A + the crossings of the runs
in T left of z, with A one integer for the whole pixel.  Then:

* T one monotone run: w is A or A + s;
* T one U: w is A, A + s between its crossings, A after both;
* T two runs whose x ranges meet at most in a point, L left of R: at every
  height L's crossings are all left of R's.  The values are A, A + s_L,
  A + n_L, A + n_L + s_R (n: net, s: the sign of the leftmost part), and
  so on; they are two consecutive integers exactly when s_R = -s_L after a
  monotone L, s_R = s_L after a U (_pair_ok);
* anything else (three runs, ranges that overlap, three parts) is refused.

Two consecutive winding values in a pixel make accumulation exact there,
for nonzero and even-odd alike (exact.py's notes).  So a path all of whose
runs pass, in every row, needs no correction.  Parts right of the canvas
are dropped by scan.py but never lie left of a pixel, and the ones moved
onto x = 0 keep every pixel's winding: the argument holds for the cells
as made.

Cost: a walk over the edges (one step per row crossed), and per run a
comparison with each run before it in its row (a table of each row's runs:
memory in proportion to the path's height, not its area; a buffer of run
ids per pixel cost scene a's big blobs 40%, measured).
"""

from __future__ import annotations

import math

import numpy as np

from ._jit import kernel

# Columns of the run table: x range, sign of the leftmost part, net sign,
# first and last pixel column.
_XMIN, _XMAX, _LEFT, _NET, _COL0, _COL1 = 0, 1, 2, 3, 4, 5

#: Most runs a row may hold (a glyph's rows hold two to six); more refuses.
ROW_RUNS = 15


@kernel
def _x_at(x0, y0, x1, y1, y):
    # The very arithmetic of exact.py's chain_entries, so that the x ranges
    # tested here are the ones exact.py's own tests see.
    return x0 + (x1 - x0) * ((y - y0) / (y1 - y0))


@kernel(inline=True)
def _pair_ok(runs, a, b):
    """Whether runs a and b may share a pixel column (module notes)."""
    if runs[a, _XMAX] <= runs[b, _XMIN]:
        left, right = a, b
    elif runs[b, _XMAX] <= runs[a, _XMIN]:
        left, right = b, a
    else:
        return False
    if runs[left, _NET] != 0.0:
        return runs[right, _LEFT] == -runs[left, _LEFT]
    return runs[right, _LEFT] == runs[left, _LEFT]


@kernel(inline=True)
def _stamp_run(row, xmin, xmax, parts, sign, lo1, hi1, lo2, hi2, straight, x_first, x_last,
               width, rows, r0, runs, n):
    """Check a finished run against the runs of its row that share a column
    with it; returns the run count, or -1 when the path is refused."""
    if parts > 2 or n >= runs.shape[0]:
        return -1
    first_left = hi1 <= lo2
    if parts == 2 and not (first_left or hi2 <= lo1):
        if not straight:
            return -1
        first_left = x_first <= x_last  # two segments from one vertex: one order
    left = math.floor(max(xmin, 0.0))
    if left >= width:
        return n  # wholly right of the canvas: left of no pixel
    right = min(math.floor(min(xmax, width)), width - 1.0)
    runs[n, _XMIN] = xmin
    runs[n, _XMAX] = xmax
    runs[n, _LEFT] = sign if parts == 1 or first_left else -sign
    runs[n, _NET] = sign if parts == 1 else 0.0
    runs[n, _COL0] = left
    runs[n, _COL1] = right
    r = int(row) - r0
    count = rows[r, 0]
    if count >= rows.shape[1] - 1:
        return -1
    for i in range(1, count + 1):
        e = rows[r, i]
        lo = max(left, runs[e, _COL0])
        hi = min(right, runs[e, _COL1])
        if lo > hi:
            continue  # no column shared
        if not _pair_ok(runs, e, n):
            return -1
        for k in range(1, i):  # a column held by e, an earlier one and this run?
            f = rows[r, k]
            if max(lo, runs[f, _COL0]) <= min(hi, runs[f, _COL1]):
                return -1
    rows[r, count + 1] = n
    rows[r, 0] = count + 1
    return n + 1


@kernel
def no_overlap(verts, starts, width, height, rows, runs):
    """(whether accumulating the closed polylines' cells is exact in every
    pixel (module notes), the row table used).  ``rows``: int64 (h, k + 1),
    for each row of the path its run count and up to k runs (more refuses),
    grown when it has fewer rows than the path; ``runs``: (m, 6) work rows,
    at most m runs (more refuses)."""
    if verts.shape[0] == 0:
        return True, rows
    y_lo = math.inf
    y_hi = -math.inf
    for i in range(verts.shape[0]):
        y_lo = min(y_lo, verts[i, 1])
        y_hi = max(y_hi, verts[i, 1])
    r0 = int(max(math.floor(y_lo), 0.0))
    r1 = int(min(math.floor(y_hi), height - 1.0))
    if r1 < r0:
        return True, rows
    if rows.shape[0] < r1 - r0 + 1:
        rows = np.empty((2 * (r1 - r0 + 1), ROW_RUNS + 1), dtype=np.int64)
    for r in range(r1 - r0 + 1):
        rows[r, 0] = 0
    n = 0
    for k in range(starts.shape[0] - 1):
        n = _contour_runs(verts, starts[k], starts[k + 1], width, height, rows, r0, runs, n)
        if n < 0:
            return False, rows
    return True, rows


@kernel(inline=True)
def _contour_runs(verts, a, b, width, height, rows, r0, runs, n):
    """Stamp the runs of contour verts[a:b]; the run count, or -1.

    The walk starts at the contour's first break point and goes round once
    and on to it again (the run that holds vertex a is walked in one
    piece); pieces are walked row by row in the direction of travel, cut
    where exact.py's chain_entries cuts them, rows clamped to the canvas
    (leaving it is a break point too)."""
    m = b - a
    if m < 2:
        return n
    walking = False  # after the first break point
    has_height = False
    open_run = False
    row = xmin = xmax = lo1 = hi1 = lo2 = hi2 = 0.0
    parts = 0
    sign = 0.0
    cur = 0.0
    pieces = 0  # non-horizontal pieces of the run; a horizontal one makes it not straight
    x_first = x_last = 0.0
    for t in range(2 * m):
        if t == m and not walking:
            break
        i = a + (t if t < m else t - m)
        j = i + 1 if i + 1 < b else a
        x0, y0, x1, y1 = verts[i, 0], verts[i, 1], verts[j, 0], verts[j, 1]
        if y0 == y1:  # in its row's run, unless on a boundary (then in none)
            if open_run and 0.0 <= y0 < height and y0 != math.floor(y0):
                pieces = 3
                xmin = min(xmin, min(x0, x1))
                xmax = max(xmax, max(x0, x1))
                if parts == 1:
                    lo1 = min(lo1, min(x0, x1))
                    hi1 = max(hi1, max(x0, x1))
                else:
                    lo2 = min(lo2, min(x0, x1))
                    hi2 = max(hi2, max(x0, x1))
            continue
        lo = max(min(y0, y1), 0.0)
        hi = min(max(y0, y1), height)
        if hi <= lo:
            continue
        has_height = True
        d = 1.0 if y1 > y0 else -1.0
        r_first = math.floor(lo)
        r_last = math.ceil(hi) - 1.0
        inside = r_first == r_last and lo == min(y0, y1) and hi == max(y0, y1)
        for s in range(int(r_last - r_first) + 1):
            prow = r_first + s if d > 0.0 else r_last - s
            ya = max(lo, prow)
            yb = min(hi, prow + 1.0)
            if inside:
                xa, xb = (x0, x1) if d > 0.0 else (x1, x0)
            else:
                xa = _x_at(x0, y0, x1, y1, ya)
                xb = _x_at(x0, y0, x1, y1, yb)
            pl, ph = min(xa, xb), max(xa, xb)
            if walking:
                if not open_run:
                    open_run = True
                    row = prow
                    xmin, xmax, lo1, hi1 = pl, ph, pl, ph
                    parts = 1
                    sign = d
                    cur = d
                    pieces = 1
                    x_first = xa if d > 0.0 else xb
                else:
                    pieces += 1
                    xmin = min(xmin, pl)
                    xmax = max(xmax, ph)
                    if d != cur:
                        parts += 1
                        cur = d
                        lo2, hi2 = pl, ph
                    elif parts == 1:
                        lo1, hi1 = min(lo1, pl), max(hi1, ph)
                    else:
                        lo2, hi2 = min(lo2, pl), max(hi2, ph)
                x_last = xb if d > 0.0 else xa
            end = yb if d > 0.0 else ya
            if end == math.floor(end):  # a break point
                if not walking:
                    walking = True
                    continue
                if open_run:
                    n = _stamp_run(row, xmin, xmax, parts, sign, lo1, hi1, lo2, hi2,
                                   pieces == 2, x_first, x_last, width, rows, r0, runs, n)
                    if n < 0:
                        return -1
                    open_run = False
                if t >= m:
                    return n  # back at the first break point
    if has_height and not walking:
        return -1  # within one row's open strip: no run has ends
    return n
