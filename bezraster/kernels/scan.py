"""Scan conversion kernels: polylines to coverage spans, exact area.

The model (the FreeType "gray" rasterizer and font-rs family)
-------------------------------------------------------------
Give every edge a direction (+1 going down in y, -1 going up).  In one pixel
row, the winding number of a point is the sum of the signed crossings to its
left.  Integrating over the row's height, a piece of edge with height dy
inside the cell at column c contributes

* ``area  = dy * (1 - (xmid - c))`` to pixel c itself: the part of the cell
  right of the piece (a trapezoid of height dy and mean width c + 1 - xmid);
* ``cover = dy`` to every pixel right of column c.

So pixel x's accumulated value is sum(cover of cells left of x) + sum(area
of the cells at x): the area-weighted winding number.  Its magnitude, after
the fill rule, is the exact coverage where edges do not cross inside the
pixel (and the usual sum-of-signed-areas approximation where they do).

Cells are produced only where edges pass (work grows with edge length);
between cells a row's value is constant, which the sweep emits as one span
(work grows with covered area only in the compositor, which fills spans).

Clipping
--------
Edges are clipped to the box [0, W] x [0, H] first.  Parts above or below
contribute to no row, parts right of W to no pixel.  Parts left of 0 are
moved onto x = 0 keeping their y extent: a pixel only sees their cover.
"""

from __future__ import annotations

import math

import numpy as np

from ._jit import kernel
from .composite import blend_span


@kernel(inline=True)
def _put_cell(cells, n, col, row, cover, area):
    """Append a cell, or add it to the last one when in the same pixel.

    Consecutive edges of a polyline share a vertex, so the first cell of an
    edge is often the last cell of the one before: merging saves a cell
    per edge for finely flattened curves (sorting and sweeping fewer).
    """
    if n > 0 and cells[n - 1, 0] == col and cells[n - 1, 1] == row:
        cells[n - 1, 2] += cover
        cells[n - 1, 3] += area
        return n
    cells[n, 0] = col
    cells[n, 1] = row
    cells[n, 2] = cover
    cells[n, 3] = area
    return n + 1


@kernel(inline=True)
def _row_piece(xa, ya, xb, yb, row, sign, width, cells, n):
    """Cells of an edge piece inside one row; y in row-local units [0, 1].

    Writes from row n of ``cells`` and returns the new count; the caller
    sized ``cells`` by edge_cell_bound.
    """
    dy = yb - ya
    if dy <= 0.0:
        return n
    # Clipping keeps x in [0, W]; clamping again costs nothing and keeps the
    # column loop bounded whatever rounding did.
    xl = min(max(min(xa, xb), 0.0), width)
    xr = min(max(max(xa, xb), 0.0), width)
    first = math.floor(xl)
    if xr <= first + 1.0:  # one column (a vertical piece on a boundary too)
        mid = (xl + xr) * 0.5
        col = math.floor(mid)
        if col < width:
            n = _put_cell(cells, n, col, row, sign * dy, sign * dy * (1.0 - (mid - col)))
        return n
    # Several columns: walk left to right.  |dy| per unit x is constant and
    # the sign is the edge's, whichever way x runs.
    slope = dy / (xr - xl)
    col = first
    x = xl
    done = 0.0
    while x < xr and col < width:
        xn = min(col + 1.0, xr)
        pdy = dy - done if xn >= xr else (xn - x) * slope
        done += pdy
        n = _put_cell(cells, n, col, row, sign * pdy,
                      sign * pdy * (1.0 - ((x + xn) * 0.5 - col)))
        x = xn
        col += 1.0
    return n


@kernel
def downward(x0, y0, x1, y1):
    """The edge with its ends in order of y, and its sign: (x0, y0, x1, y1,
    +1 going down, -1 going up).  A plain call (no array arguments), which
    LLVM inlines as it does _x_at."""
    if y0 > y1:
        return x1, y1, x0, y0, -1.0
    return x0, y0, x1, y1, 1.0


@kernel(inline=True)
def _walk_edge(x0, y0, x1, y1, width, cells, n, band_lo, band_hi):
    """Cells of an edge lying inside the clip box, row by row, in the rows
    [band_lo, band_hi) only (see bands.py).  Every row crossing is computed
    from the edge's own end points, so a band's cells are exactly those the
    whole walk makes in its rows."""
    if y0 == y1:
        return n
    x0, y0, x1, y1, sign = downward(x0, y0, x1, y1)
    # x at a row boundary by the fraction of the edge's height (in [0, 1]):
    # a slope dx/dy could overflow for a near-horizontal edge (tiny dy),
    # and 0 * inf is NaN, which would send the column walk astray.
    lo = min(x0, x1)
    hi = max(x0, x1)
    row = math.floor(y0)
    ya = y0
    xa = x0
    if row < band_lo:
        if y1 <= band_lo:
            return n
        row = band_lo
        ya = band_lo
        xa = _clamp(_x_at(x0, y0, x1, y1, ya), lo, hi)
    while ya < y1 and row < band_hi:
        yb = min(row + 1.0, y1)
        xb = x1 if yb >= y1 else _clamp(_x_at(x0, y0, x1, y1, yb), lo, hi)
        n = _row_piece(xa, ya - row, xb, yb - row, row, sign, width, cells, n)
        ya = yb
        xa = xb
        row += 1.0
    return n


@kernel
def _x_at(x0, y0, x1, y1, y):
    return x0 + (x1 - x0) * ((y - y0) / (y1 - y0))


@kernel
def _y_at(x0, y0, x1, y1, x):
    return y0 + (y1 - y0) * ((x - x0) / (x1 - x0))


@kernel
def bounds(points):
    """(x min, y min, x max, y max) of points (n, 2); inf, -inf when empty."""
    x0 = y0 = math.inf
    x1 = y1 = -math.inf
    for i in range(points.shape[0]):
        x0 = min(x0, points[i, 0])
        x1 = max(x1, points[i, 0])
        y0 = min(y0, points[i, 1])
        y1 = max(y1, points[i, 1])
    return x0, y0, x1, y1


@kernel
def edge_cell_bound(x0, y0, x1, y1, width, height):
    """At most how many cells add_edge makes for this edge.

    Each row piece touches (columns spanned + 1) cells; over the edge that
    is at most |dx| + rows + 1, plus the part moved onto x = 0 (rows + 1).
    """
    if y0 == y1:
        return 0
    dx = min(abs(x1 - x0), width)
    rows = min(abs(y1 - y0), height)
    return int(dx + 2.0 * rows) + 6


@kernel
def _clamp(v, a, b):
    """v clamped to the interval between a and b (in either order)."""
    return min(max(v, min(a, b)), max(a, b))


@kernel(inline=True)
def add_edge(x0, y0, x1, y1, width, height, cells, n, band_lo, band_hi):
    """Clip an edge to [0, W] x [0, H] and append its cells in the rows
    [band_lo, band_hi) (0 and H for all of them) from row n of ``cells``.

    Every cut point is clamped to the edge's own extent, so rounding can
    never move a piece outside the box (a piece outside would make the row
    walk run over rows that do not exist).
    """
    if y0 == y1 or max(y0, y1) <= band_lo or min(y0, y1) >= band_hi:
        return n
    # Clip in y.
    if y0 < 0.0 or y0 > height:
        yc = 0.0 if y0 < 0.0 else height
        x0, y0 = _clamp(_x_at(x0, y0, x1, y1, yc), x0, x1), yc
    if y1 < 0.0 or y1 > height:
        yc = 0.0 if y1 < 0.0 else height
        x1, y1 = _clamp(_x_at(x0, y0, x1, y1, yc), x0, x1), yc
    if y0 == y1 or (x0 >= width and x1 >= width):
        return n
    # At most two pieces, walked in this order: the part left of x = 0, moved
    # onto x = 0, then the rest (the left part first even when it is the
    # edge's end, as cell merging in _put_cell has always seen them).  One
    # _walk_edge call site in a loop, not one per case: each inlined site is
    # typed and compiled again (four sites were half of edge_cells' compile).
    lx0 = ly0 = lx1 = ly1 = 0.0
    left = False
    if x0 <= 0.0 and x1 <= 0.0:  # wholly left: only its cover counts
        x0 = x1 = 0.0
    elif x0 < 0.0 or x1 < 0.0:
        # Cut at x = 0 (the left part moves onto x = 0); pieces are walked
        # in the edge's own direction.
        ym = _clamp(_y_at(x0, y0, x1, y1, 0.0), y0, y1)
        left = True
        if x0 < 0.0:
            ly0, ly1 = y0, ym
            x0, y0 = 0.0, ym
        else:
            ly0, ly1 = ym, y1
            x1, y1 = 0.0, ym
    if x0 > width or x1 > width:  # cut at x = W: the right part is dropped
        ym = _clamp(_y_at(x0, y0, x1, y1, width), y0, y1)
        if x0 > width:
            x0, y0 = width, ym
        else:
            x1, y1 = width, ym
    for piece in range(0 if left else 1, 2):
        if piece == 0:
            ax, ay, bx, by = lx0, ly0, lx1, ly1
        else:
            ax, ay, bx, by = x0, y0, x1, y1
        n = _walk_edge(ax, ay, bx, by, width, cells, n, band_lo, band_hi)
    return n


@kernel(inline=True)
def add_edge_fast(x0, y0, x1, y1, width, height, cells, n, band_lo, band_hi):
    """add_edge, with a shortcut for the commonest edge of a finely flattened
    curve: inside the canvas and within one pixel row."""
    row = math.floor(y0)
    if (row == math.floor(y1) and band_lo <= y0 and y1 < band_hi
            and 0.0 <= min(x0, x1) and max(x0, x1) <= width):
        # One _row_piece site (each inlined site is compiled again).
        if y0 < y1:
            xa, ya, xb, yb, sign = x0, y0, x1, y1, 1.0
        else:
            xa, ya, xb, yb, sign = x1, y1, x0, y0, -1.0
        return _row_piece(xa, ya - row, xb, yb - row, row, sign, width, cells, n)
    return add_edge(x0, y0, x1, y1, width, height, cells, n, band_lo, band_hi)


@kernel(inline=True)
def add_edge_aliased(x0, y0, x1, y1, width, height, cells, n, band_lo, band_hi):
    """Pixel-centre sampling: one full-strength cell per row centre crossed.

    A row's centre y = r + 0.5 counts when y0 <= yc < y1 (half open, so a
    vertex shared by two edges counts once); the crossing at xc turns on
    the pixels whose centres c + 0.5 are >= xc, i.e. from ceil(xc - 0.5).
    """
    if y0 == y1:
        return n
    x0, y0, x1, y1, sign = downward(x0, y0, x1, y1)
    r0 = max(band_lo, math.ceil(y0 - 0.5))
    r1 = min(band_hi - 1.0, math.ceil(y1 - 0.5) - 1.0)
    row = r0
    while row <= r1:
        xc = _x_at(x0, y0, x1, y1, row + 0.5)
        col = max(0.0, math.ceil(xc - 0.5))
        if col < width:
            cells[n, 0] = col
            cells[n, 1] = row
            cells[n, 2] = sign
            cells[n, 3] = sign
            n += 1
        row += 1.0
    return n


@kernel
def without_left_polylines(verts, starts):
    """The closed polylines less those wholly left of the raster (no x > 0).

    Clipping moves such a polyline onto x = 0 (module notes), where its
    edges still make cells; but the winding right of a closed polyline
    that lies wholly left is 0, so its cells cancel in every row (to
    rounding) and it can go.  It must: the exact overlap pass would see
    every such polyline as pieces stacked on column 0, one group of
    thousands of pieces (a fuzzed stroke's 3131 dashes far left of the
    canvas: 7.4 s).  Returns the inputs themselves when none is dropped."""
    kept_verts = 0
    kept = 0
    for c in range(starts.shape[0] - 1):
        if _reaches_right_of_zero(verts, starts[c], starts[c + 1]):
            kept_verts += starts[c + 1] - starts[c]
            kept += 1
    if kept == starts.shape[0] - 1:
        return verts, starts
    out = np.empty((kept_verts, 2))
    out_starts = np.empty(kept + 1, dtype=np.int64)
    m = 0
    k = 0
    for c in range(starts.shape[0] - 1):
        a = starts[c]
        b = starts[c + 1]
        if _reaches_right_of_zero(verts, a, b):
            out_starts[k] = m
            for i in range(a, b):  # a loop: slice assignment compiles numba's
                out[m, 0] = verts[i, 0]  # broadcasting check and its messages
                out[m, 1] = verts[i, 1]
                m += 1
            k += 1
    out_starts[kept] = m
    return out, out_starts


@kernel
def _reaches_right_of_zero(verts, a, b):
    for i in range(a, b):
        if verts[i, 0] > 0.0:
            return True
    return False


@kernel
def cell_bound(verts, starts, width, height):
    """At most how many cells the closed polylines make (edge_cell_bound)."""
    total = 0
    for c in range(starts.shape[0] - 1):
        a = starts[c]
        b = starts[c + 1]
        for i in range(a, b):
            j = i + 1 if i + 1 < b else a
            total += edge_cell_bound(verts[i, 0], verts[i, 1], verts[j, 0], verts[j, 1],
                                     width, height)
    return total


@kernel(inline=True)
def edge_cells(verts, i, j, width, height, antialias, cells, n, band_lo, band_hi):
    """The cells of edge verts[i] -> verts[j] in rows [band_lo, band_hi).

    Inlined into cells_from, its one caller (cells_of, fill.fill_pooled and
    bands.banded_spans all go through cells_from, so the walk is compiled
    once): a call per edge counted the references of its two arrays, a
    fifth of a glyph's cells (docs/measurements.md)."""
    if antialias:
        return add_edge_fast(verts[i, 0], verts[i, 1], verts[j, 0], verts[j, 1],
                             width, height, cells, n, band_lo, band_hi)
    return add_edge_aliased(verts[i, 0], verts[i, 1], verts[j, 0], verts[j, 1],
                            width, height, cells, n, band_lo, band_hi)


@kernel
def polylines_to_cells(verts, starts, width, height, antialias):
    """Cells (col, row, cover, area) of closed polylines, unsorted."""
    return cells_of(verts, starts, width, height, antialias,
                    cell_bound(verts, starts, width, height))


@kernel
def cells_of(verts, starts, width, height, antialias, bound):
    """polylines_to_cells with the cell bound already known."""
    cells = np.empty((bound, 4))
    n, _, _ = cells_from(verts, starts, 0, 0, width, height, antialias, cells, 0, bound,
                         0.0, height)
    return cells[:n]


@kernel
def cells_from(verts, starts, c, i, width, height, antialias, cells, n, limit, band_lo,
               band_hi):
    """Cells of the closed polylines' edges in rows [band_lo, band_hi), from
    edge i of contour c on (each contour's closing edge last), added at
    cells[n:] until more than ``limit`` are there.  Returns (n, c, i): where
    to resume, c being the contour count when every edge is done.  The
    banded scan (bands.py) empties ``cells`` between calls; cells_of makes
    them all in one."""
    while c < starts.shape[0] - 1:
        a = starts[c]
        b = starts[c + 1]
        i = max(i, a)
        while b - a >= 2 and i < b:
            if n > limit:
                return n, c, i
            j = i + 1 if i + 1 < b else a
            n = edge_cells(verts, i, j, width, height, antialias, cells, n, band_lo, band_hi)
            i += 1
        c += 1
    return n, c, i


@kernel
def cells_by_row(cells):
    """Order of cells by (row, column): (order, row_start, first_row).

    Two counting sorts (LSD radix): by column, then stably by row, so the
    work is linear in cells plus the path's width and height in pixels
    (never the canvas's).  Row r's cells are order[row_start[r]:row_start[r+1]].
    """
    n = cells.shape[0]
    if n == 0:
        return np.empty(0, dtype=np.int64), np.zeros(1, dtype=np.int64), 0
    c0, r0, c1, r1 = cell_extent(cells)
    col_next = np.zeros(c1 - c0 + 2, dtype=np.int64)
    for i in range(n):
        col_next[int(cells[i, 0]) - c0 + 1] += 1
    for c in range(c1 - c0 + 1):
        col_next[c + 1] += col_next[c]
    by_col = np.empty(n, dtype=np.int64)
    for i in range(n):
        c = int(cells[i, 0]) - c0
        by_col[col_next[c]] = i
        col_next[c] += 1
    rows = r1 - r0 + 1
    row_start = np.zeros(rows + 1, dtype=np.int64)
    for i in range(n):
        row_start[int(cells[i, 1]) - r0 + 1] += 1
    for r in range(rows):
        row_start[r + 1] += row_start[r]
    fill = row_start[:-1].copy()
    order = np.empty(n, dtype=np.int64)
    for k in range(n):
        i = by_col[k]
        r = int(cells[i, 1]) - r0
        order[fill[r]] = i
        fill[r] += 1
    return order, row_start, r0


#: An accumulated winding above 1 + OVERLAP_EPS means parts of the path
#: overlap there (closed contours sum to whole numbers up to rounding).
OVERLAP_EPS = 1e-6

#: Coverage below this is no coverage: it is rounding left by cells that
#: cancel (a closed contour's cover sums to zero only up to rounding), and
#: at 8 bits it would round to 0 anyway.
MIN_COVERAGE = 1e-9


@kernel(inline=True)
def _put_span(span_pos, span_cov, m, row, x0, x1, cov):
    """Append span (row, x0, x1) with coverage cov unless it is no coverage."""
    if cov <= MIN_COVERAGE:
        return m
    span_pos[m, 0] = row
    span_pos[m, 1] = x0
    span_pos[m, 2] = x1
    span_cov[m] = cov
    return m + 1


@kernel
def apply_fill_rule(value, evenodd):
    """Coverage in [0, 1] from an area-weighted winding value."""
    v = abs(value)
    if evenodd:
        v = v - 2.0 * math.floor(v * 0.5)  # triangle wave: 1 full, 2 empty
        if v > 1.0:
            v = 2.0 - v
        return v
    return min(v, 1.0)


@kernel
def sweep(cells, order, row_start, first_row, width, evenodd):
    """Spans of constant coverage: (rows_x0_x1 int64 (m, 3), coverage (m,),
    hot): hot lists the rows where some |accumulated value| exceeds
    1 + OVERLAP_EPS, which happens only where parts of the path overlap
    (see fill.resolved_spans).

    Zero-coverage runs are left out.  Each group of cells in one column
    gives a one-pixel span; the run up to the next group gets the running
    cover.
    """
    n = cells.shape[0]
    rows = row_start.shape[0] - 1
    span_pos = np.empty((2 * n + rows + 1, 3), dtype=np.int64)
    span_cov = np.empty(2 * n + rows + 1)
    m = 0
    hot = np.empty(rows, dtype=np.int64)
    n_hot = 0
    for r in range(rows):
        peak = 0.0
        lo = row_start[r]
        hi = row_start[r + 1]
        acc = 0.0
        i = lo
        while i < hi:
            col = cells[order[i], 0]
            area = 0.0
            cover = 0.0
            while i < hi and cells[order[i], 0] == col:
                area += cells[order[i], 3]
                cover += cells[order[i], 2]
                i += 1
            m = _put_span(span_pos, span_cov, m, first_row + r, int(col), int(col) + 1,
                          apply_fill_rule(acc + area, evenodd))
            peak = max(peak, abs(acc + area))
            acc += cover
            peak = max(peak, abs(acc))
            nxt = cells[order[i], 0] if i < hi else width
            if nxt > col + 1.0:
                m = _put_span(span_pos, span_cov, m, first_row + r, int(col) + 1, int(nxt),
                              apply_fill_rule(acc, evenodd))
        if peak > 1.0 + OVERLAP_EPS:
            hot[n_hot] = first_row + r
            n_hot += 1
    return span_pos[:m], span_cov[:m], hot[:n_hot]


#: Dense accumulation is used when the cells' bounding box has at most this
#: many pixels per cell: scanning a pixel costs about a nanosecond, sorting
#: and sweeping a cell tens of nanoseconds.  It also bounds the buffer by
#: the edge length, never by the canvas.
DENSE_PIXELS_PER_CELL = 10.0


@kernel
def cell_extent(cells):
    """(first column, first row, last column, last row) of nonempty cells."""
    c0 = c1 = int(cells[0, 0])
    r0 = r1 = int(cells[0, 1])
    for i in range(1, cells.shape[0]):
        c = int(cells[i, 0])
        r = int(cells[i, 1])
        c0 = min(c0, c)
        c1 = max(c1, c)
        r0 = min(r0, r)
        r1 = max(r1, r)
    return c0, r0, c1, r1


@kernel
def sweep_dense(cells, width, evenodd, scratch):
    """Dense sweep of any cells (see _sweep_dense)."""
    if cells.shape[0] == 0:
        return np.empty((0, 3), dtype=np.int64), np.empty(0), scratch, np.empty(0, dtype=np.int64)
    return _sweep_dense(cells, cell_extent(cells), width, evenodd, scratch)


@kernel
def _sweep_dense(cells, extent, width, evenodd, scratch):
    """The same spans as cells_by_row + sweep, without sorting.

    Cells are accumulated into a buffer over their bounding box (plus one
    column): a cell's area goes to its own column and cover - area to the
    next, so that a prefix sum along the row gives each pixel's value
    (the font-rs layout).  A run of equal prefix sums is one span; after the
    last column the value holds to the canvas's right edge.

    ``scratch``: an all-zero float64 buffer to accumulate in, used when big
    enough (fresh memory costs a page fault per 4 KiB on first touch, as
    much as the whole sweep); it is left all zero again.  Returns (spans
    positions, coverage, the buffer used, hot rows as in sweep), so the caller
    can keep a larger buffer for next time.
    """
    n = cells.shape[0]
    span_pos = np.empty((2 * n + 1, 3), dtype=np.int64)
    span_cov = np.empty(2 * n + 1)
    c0, r0, c1, r1 = extent
    w = c1 - c0 + 2
    rows = r1 - r0 + 1
    if scratch.shape[0] < rows * w:
        scratch = np.zeros(rows * w)
    accumulate(cells, n, scratch, r0, c0, w)
    m = 0
    hot = np.empty(rows, dtype=np.int64)
    n_hot = 0
    right = int(width)
    nothing = np.empty(0, dtype=np.uint32)  # no pixels: the spans are stored
    for r in range(rows):
        m, peak = _sweep_row(scratch[r * w:(r + 1) * w], r0 + r, c0, right, evenodd,
                             span_pos, span_cov, m, False, nothing, 0, 0)
        if peak > 1.0 + OVERLAP_EPS:
            hot[n_hot] = r0 + r
            n_hot += 1
    return span_pos[:m], span_cov[:m], scratch, hot[:n_hot]


@kernel(inline=True)
def accumulate(cells, n, scratch, r0, c0, w):
    """Add cells[:n] into the dense buffer of rows from r0, columns from c0,
    w columns a row: a cell's area to its own column, cover - area to the
    next (see _sweep_dense)."""
    for i in range(n):
        k = (int(cells[i, 1]) - r0) * w + int(cells[i, 0]) - c0
        scratch[k] += cells[i, 3]
        scratch[k + 1] += cells[i, 2] - cells[i, 3]


@kernel(inline=True)
def sweep_row(acc, row, c0, right, evenodd, span_pos, span_cov, m):
    """Append the spans of one accumulated row (acc, from column c0; the
    value after its last column holds to column ``right``) and zero it.
    Returns (span count, peak |accumulated value|)."""
    return _sweep_row(acc, row, c0, right, evenodd, span_pos, span_cov, m, False,
                      np.empty(0, dtype=np.uint32), 0, 0)


@kernel(inline=True)
def _sweep_row(acc, row, c0, right, evenodd, span_pos, span_cov, m, composite, flat, base,
               color):
    """sweep_row, each span stored (composite False) or composited at once
    into ``flat`` (the row's pixel x is flat[base + x]; composite.blend_span,
    composite_spans' pixels), the sweep's one difference: the spans are
    the same either way.  Returns (span count, peak)."""
    value = 0.0
    peak = 0.0
    start = 0
    for c in range(acc.shape[0]):
        delta = acc[c]
        if delta == 0.0:
            continue
        acc[c] = 0.0
        if c > start:
            m = _emit_span(span_pos, span_cov, m, row, c0 + start, c0 + c,
                           apply_fill_rule(value, evenodd), composite, flat, base, color)
        start = c
        value += delta
        peak = max(peak, abs(value))
    if c0 + start < right:
        m = _emit_span(span_pos, span_cov, m, row, c0 + start, right,
                       apply_fill_rule(value, evenodd), composite, flat, base, color)
    return m, peak


@kernel(inline=True)
def _emit_span(span_pos, span_cov, m, row, x0, x1, cov, composite, flat, base, color):
    """_sweep_row's span action: _put_span, or blend_span unless it is no
    coverage (the same test)."""
    if not composite:
        return _put_span(span_pos, span_cov, m, row, x0, x1, cov)
    if cov > MIN_COVERAGE:
        blend_span(flat, base + x0, base + x1, cov, color)
    return m


@kernel
def sweep_composite(cells, extent, width, evenodd, scratch, pixels, color):
    """_sweep_dense's spans composited as they are found (_sweep_row), without
    storing them.  Returns the buffer used (see _sweep_dense)."""
    c0, r0, c1, r1 = extent
    w = c1 - c0 + 2
    rows = r1 - r0 + 1
    if scratch.shape[0] < rows * w:
        scratch = np.zeros(rows * w)
    accumulate(cells, cells.shape[0], scratch, r0, c0, w)
    flat = pixels.reshape(-1)
    right = int(width)
    # No span is stored: the span arrays are views of nothing, for typing.
    for r in range(rows):
        _sweep_row(scratch[r * w:(r + 1) * w], r0 + r, c0, right, evenodd, cells[:0],
                   scratch[:0], 0, True, flat, (r0 + r) * pixels.shape[1], color)
    return scratch


@kernel
def dense_extent(cells):
    """(whether cells_to_spans sweeps these cells densely, their extent)."""
    if cells.shape[0] == 0:
        return False, (0, 0, 0, 0)
    extent = cell_extent(cells)
    c0, r0, c1, r1 = extent
    return (c1 - c0 + 2.0) * (r1 - r0 + 1.0) <= DENSE_PIXELS_PER_CELL * cells.shape[0], extent


@kernel
def cells_to_spans(cells, width, evenodd, scratch):
    """Spans from unsorted cells, densely or by sorting, whichever is cheaper.

    Returns (positions, coverage, scratch, hot rows) as sweep_dense does.
    """
    n = cells.shape[0]
    if n > 0:
        extent = cell_extent(cells)
        c0, r0, c1, r1 = extent
        if (c1 - c0 + 2.0) * (r1 - r0 + 1.0) <= DENSE_PIXELS_PER_CELL * n:
            return _sweep_dense(cells, extent, width, evenodd, scratch)
    order, row_start, first_row = cells_by_row(cells)
    pos, cov, hot = sweep(cells, order, row_start, first_row, width, evenodd)
    return pos, cov, scratch, hot
