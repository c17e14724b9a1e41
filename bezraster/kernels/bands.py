"""Banded scan conversion: big paths a band of rows at a time.

Why
---
A path makes about one cell per pixel of edge length (scan.py), and a
one-pass conversion holds all of them at once, with up to two spans each:
a 10,000-segment zigzag across 4096 x 4096 px is 41 million cells, over
3 GB of cells and spans.  Converted in bands of rows, the memory is one
band's accumulation buffer, whatever the edge length.

How
---
Paths whose cell bound (scan.cell_bound) is at most BAND_CELLS are converted
in one pass, exactly as before banding existed: that is every ordinary path
(all the goldens, the benchmark scenes).  A larger path is cut into bands of
rows, each at most BAND_PIXELS pixels of the path's column range.  For each
band every edge is walked for the band's rows only (scan.add_edge with band
limits, which makes exactly the cells the whole walk makes in those rows),
into a chunk of CHUNK_CELLS cells that is added into the band's dense
accumulation buffer whenever it fills; the band's rows are then swept into
spans and composited (or collected) row by row.  Work is the same as one
pass (cells, plus one y test per edge and band); memory is BAND_PIXELS
doubles (32 MiB) and a chunk (about 2 MiB), independent of the path.

Exact where the path overlaps itself
------------------------------------
A banded path gets the corrections a one-pass path gets from
fill.resolved_spans (kernels/exact.py), band by band: for each band the
correction cells of its rows are added into its buffer before its rows are
swept, so each pixel is the one-pass value up to the order of the float
additions.  The monotone chains are made once for the path; a band takes
the chains that reach it.

exact.py's pass costs about 180 ns an entry (a chain in a row), several
times a cell, and a big path has as many entries as cells: a 10,000-tooth
zigzag's 41 million would have taken 7 s against the fill's 0.9 s.  So a
band is screened first, as one tall row (_span_clear): when every chain
reaching it runs through all its rows, their x ranges over the band meet
at most in points, and the windings of each group of them sharing pixel
columns are two consecutive values (or for nonzero all >= 1 or all <= -1),
every horizontal line of the band meets the chains in one order and each
pixel holds only its group's windings, so accumulation is exact there.
That clears a zigzag's or a dash pattern's band for a few comparisons a
chain.  A band not cleared is cut into slices of at most EXACT_ENTRIES
entries, each screened the same way, then row by row (a row's entries from
their edges); only the rows no screen clears go through exact.py's pass.

Memory, besides the band's buffer: the chains and their extents, and one
x range per chain reaching the band for its tall screen (at most 80 bytes a
vertex of the path, like the path itself); the x ranges of one slice's
entries (24 bytes each) and exact.py's tables of the rows it resolves
(about 130 bytes an entry): at most EXACT_ENTRIES entries, 40 MiB, except
that a row with more entries is taken alone (a row's entries are at most
the path's chains).  Entries are made per slice, never for a whole band,
so this holds whatever the band's height.
"""

from __future__ import annotations

import math

import numpy as np

from ._jit import kernel
from .composite import composite_spans
from .exact import _column, _edge_ends, _linear_between, _x_at, chain_fixes, monotone_chains
from .scan import accumulate, bounds, cells_from, sweep_row

#: Paths whose cell bound is at most this (32 MiB of cells) are converted in
#: one pass; larger ones in bands.
BAND_CELLS = 1 << 20

#: Most pixels of one band's accumulation buffer (float64: 32 MiB).
BAND_PIXELS = 1 << 22

#: Pixels of a band that fits a core's cache (2 MiB): cells land in it in
#: the order edges are walked, a row apart from one another, and a buffer
#: that misses the cache costs several times the walk.  Bands this small
#: are used when edges are long enough (EDGE_PASS_CELLS) to pay for
#: passing over every edge once per band.
CACHE_PIXELS = 1 << 18

#: Cells a band should have per edge of the path for the pass over the
#: edges (a y test each) to cost little beside walking the cells.
EDGE_PASS_CELLS = 8

#: Cells made between two additions into the band's buffer.
CHUNK_CELLS = 1 << 16


@kernel
def cell_window(verts, width, height):
    """(first column, last column, first row, end row) cells can fall in."""
    xmin, ymin, xmax, ymax = bounds(verts)
    c0 = int(math.floor(min(max(xmin, 0.0), width - 1.0)))
    # +1: pixel-centre sampling turns on the pixel right of x.5 (aliased).
    c1 = int(math.floor(min(max(xmax, 0.0), width - 1.0))) + 1
    c1 = min(c1, int(width) - 1)
    r0 = int(math.floor(min(max(ymin, 0.0), height)))
    r1 = int(math.ceil(min(max(ymax, 0.0), height)))
    return c0, c1, r0, r1


@kernel
def emit_spans(pos, cov, pixels, color, collect, out_pos, out_cov, m):
    """Composite spans into pixels, or append them to (out_pos, out_cov)
    (first m rows used; grown by doubling).  Returns (out_pos, out_cov, m)."""
    k = pos.shape[0]
    if not collect:
        composite_spans(pixels, pos, cov, color)
        return out_pos, out_cov, m
    if m + k > out_pos.shape[0]:
        size = max(2 * out_pos.shape[0], m + k, 1024)
        grown_pos = np.empty((size, 3), dtype=np.int64)
        grown_cov = np.empty(size)
        grown_pos[:m] = out_pos[:m]
        grown_cov[:m] = out_cov[:m]
        out_pos, out_cov = grown_pos, grown_cov
    out_pos[m:m + k] = pos
    out_cov[m:m + k] = cov
    return out_pos, out_cov, m + k


@kernel
def band_rows(rows, w, bound, edges):
    """Rows per band for ``rows`` rows of w pixels, ``bound`` cells (at
    most) from ``edges`` edges: within BAND_PIXELS, and cache-sized where
    the cells per edge and band allow it."""
    by_memory = (rows * w + BAND_PIXELS - 1) // BAND_PIXELS
    by_cache = (rows * w + CACHE_PIXELS - 1) // CACHE_PIXELS
    count = max(1, by_memory, min(by_cache, bound // (EDGE_PASS_CELLS * max(edges, 1))))
    return (rows + count - 1) // count


@kernel
def banded_spans(verts, starts, width, height, evenodd, antialias, bound, band, slice_entries,
                 pixels, color, collect, scratch):
    """Scan-convert closed polylines band by band (see the module notes).

    ``bound``: the path's cell bound; ``band``: rows per band, or 0 for
    band_rows' choice; ``slice_entries``: most entries of the overlap pass
    at once, or 0 for EXACT_ENTRIES.  Returns (positions, coverage, scratch): the spans
    were composited into ``pixels`` (collect False; none are returned) or
    are returned (collect True).  ``scratch``: an all-zero float64 buffer,
    used when big enough and left all zero (see scan.sweep_dense).
    """
    c0, c1, first, end = cell_window(verts, width, height)
    w = c1 - c0 + 2
    if band <= 0:
        band = band_rows(end - first, w, bound, verts.shape[0])
    if scratch.shape[0] < band * w:
        scratch = np.zeros(band * w)
    chains = monotone_chains(verts, starts) if antialias else np.empty((0, 5), dtype=np.int64)
    extent = chain_extents(verts, chains)
    if slice_entries <= 0:
        slice_entries = EXACT_ENTRIES
    slack = int(width) + 2 * band + 8  # the most cells one edge makes in a band
    chunk = np.empty((CHUNK_CELLS + slack, 4))
    out_pos = np.empty((0, 3), dtype=np.int64)
    out_cov = np.empty(0)
    m = 0
    row_pos = np.empty((w + 2, 3), dtype=np.int64)
    row_cov = np.empty(w + 2)
    right = int(width)
    for lo in range(first, end, band):
        hi = min(lo + band, end)
        n, c, i = cells_from(verts, starts, 0, 0, width, height, antialias, chunk, 0,
                             CHUNK_CELLS, float(lo), float(hi))
        while c < starts.shape[0] - 1:  # a full chunk: add it in and go on
            accumulate(chunk, n, scratch, lo, c0, w)
            n, c, i = cells_from(verts, starts, c, i, width, height, antialias, chunk, 0,
                                 CHUNK_CELLS, float(lo), float(hi))
        accumulate(chunk, n, scratch, lo, c0, w)
        if chains.shape[0] >= 2:
            add_band_fixes(verts, chains, extent, width, lo, hi, evenodd, slice_entries, scratch,
                           c0, w)
        for r in range(lo, hi):
            k, _ = sweep_row(scratch[(r - lo) * w:(r - lo + 1) * w], r, c0, right, evenodd,
                             row_pos, row_cov, 0)
            out_pos, out_cov, m = emit_spans(row_pos[:k], row_cov[:k], pixels, color, collect,
                                             out_pos, out_cov, m)
    return out_pos[:m], out_cov[:m], scratch


# --- the exact overlap pass, a band at a time ---------------------------

#: Most entries (one chain's part in one row, see exact.py) that the overlap
#: pass of a band holds at once: rows are taken in slices of at most this
#: many (a row with more is taken alone).  About 150 bytes an entry with
#: exact.py's tables of the rows it resolves: 40 MiB.
EXACT_ENTRIES = 1 << 18

#: Rows to resolve (_row_clear fails) closer than this are resolved in one
#: call of exact.py's pass, which walks the edges of every chain it is given.
RUN_GAP = 8


@kernel
def chain_extents(verts, chains):
    """(k, 2): the y extent (low, high) of each chain, from its end vertices
    (a chain is monotone in y)."""
    ext = np.empty((chains.shape[0], 2))
    for c in range(chains.shape[0]):
        p, _ = _edge_ends(verts, chains, c, 0)
        _, q = _edge_ends(verts, chains, c, chains[c, 3] - 1)
        ext[c, 0] = min(verts[p, 1], verts[q, 1])
        ext[c, 1] = max(verts[p, 1], verts[q, 1])
    return ext


@kernel(inline=True)
def _chain_rows(extent, c, lo, hi):
    """The rows [a, b] of [lo, hi) where chain c has an entry (one each)."""
    a = max(math.floor(extent[c, 0]), lo)
    b = min(math.ceil(extent[c, 1]) - 1, hi - 1)
    return int(a), int(b)


@kernel
def _reaching(chains, extent, ids, s, t, out):
    """The chains of ``ids`` that have an entry in rows [s, t), into out;
    returns their count."""
    k = 0
    for u in range(ids.shape[0]):
        a, b = _chain_rows(extent, ids[u], s, t)
        if a <= b:
            out[k] = ids[u]
            k += 1
    return k


@kernel
def add_band_fixes(verts, chains, extent, width, lo, hi, evenodd, slice_entries, scratch, c0,
                   w):
    """Add the correction cells of exact.py for rows [lo, hi) into the band's
    buffer (rows from lo, columns from c0, w a row).

    The band is screened as one tall row first (_span_clear), then each
    slice of rows of at most ``slice_entries`` entries, then the rows of a
    slice one by one (slice_fixes): a zigzag's or a run of dashes' band is
    cleared at once, for a few comparisons per chain."""
    act = np.empty(chains.shape[0], dtype=np.int64)
    k = _reaching(chains, extent, np.arange(chains.shape[0]), lo, hi, act)
    act = act[:k]
    xr = np.empty((k, 2))
    order = np.empty(k, dtype=np.int64)
    if k < 2 or _span_clear(verts, chains, extent, act, lo, hi, width, evenodd, xr, order):
        return
    rows = hi - lo
    count = np.zeros(rows + 1, dtype=np.int64)
    for u in range(k):
        a, b = _chain_rows(extent, act[u], lo, hi)
        count[a - lo] += 1
        count[b - lo + 1] -= 1
    for r in range(rows):
        count[r + 1] += count[r]
    sub = np.empty(k, dtype=np.int64)
    s = 0
    while s < rows:
        t = s + 1
        total = count[s]
        while t < rows and total + count[t] <= slice_entries:
            total += count[t]
            t += 1
        m = _reaching(chains, extent, act, lo + s, lo + t, sub)
        if m >= 2 and not (t - s > 1 and _span_clear(verts, chains, extent, sub[:m], lo + s,
                                                     lo + t, width, evenodd, xr, order)):
            fixes = slice_fixes(verts, chains, extent, sub[:m], width, lo + s, lo + t, evenodd)
            accumulate(fixes, fixes.shape[0], scratch, lo, c0, w)
        s = t


@kernel
def _vertex_y(verts, chains, c, j):
    """y of vertex j (0 to the edge count) of chain c."""
    m = chains[c, 1]
    return verts[chains[c, 0] + (chains[c, 2] + j) % m, 1]


@kernel
def _first_edge(verts, chains, c, s, t):
    """The first edge of chain c that can reach y in [s, t] (its far end
    reaches the range's near side), by bisection: a chain is monotone."""
    down = chains[c, 4] > 0
    lo = 0
    hi = chains[c, 3]
    while lo < hi:
        mid = (lo + hi) // 2
        y = _vertex_y(verts, chains, c, mid + 1)
        if (y >= s) if down else (y <= t):
            hi = mid
        else:
            lo = mid + 1
    return lo


@kernel
def _span_range(verts, chains, c, s, t):
    """(xmin, xmax) of chain c over y in [s, t] (closed: a wider range than
    exact.py's entries, which only makes the screen stricter).  Horizontal
    edges are left out: zero height, and their ends are those of the edges
    beside them, or lie on the range's top or bottom (a dash's ends)."""
    a = chains[c, 0]
    m = chains[c, 1]
    down = chains[c, 4] > 0
    xmin = math.inf
    xmax = -math.inf
    j = _first_edge(verts, chains, c, s, t)
    q = a + (chains[c, 2] + j) % m
    for _ in range(j, chains[c, 3]):
        p = q
        q = p + 1 if p + 1 < a + m else a
        x0, y0, x1, y1 = verts[p, 0], verts[p, 1], verts[q, 0], verts[q, 1]
        if (y0 > t) if down else (y0 < s):
            break
        if y0 == y1:
            continue  # at the ends of the edges beside it, or on the range's edge
        xa = _x_at(x0, y0, x1, y1, min(max(y0, s), t))
        xb = _x_at(x0, y0, x1, y1, min(max(y1, s), t))
        xmin = min(xmin, min(xa, xb))
        xmax = max(xmax, max(xa, xb))
    return xmin, xmax


@kernel
def _span_clear(verts, chains, extent, act, s, t, width, evenodd, xr, order):
    """Whether accumulation is exact in every pixel of rows [s, t), judged as
    one tall row from the chains ``act`` reaching them: each must run
    through the whole height, and their x ranges over it pass _linear_rows.
    Costs a comparison per chain when one ends inside (the usual verdict
    where the path has detail), else a bisection and the chains' edges
    within the rows."""
    for u in range(act.shape[0]):
        c = act[u]
        if not (extent[c, 0] <= s and extent[c, 1] >= t):
            return False
    for u in range(act.shape[0]):
        xr[u, 0], xr[u, 1] = _span_range(verts, chains, act[u], float(s), float(t))
    return _linear_rows(xr, act, chains, 0, act.shape[0], width, evenodd, order)


@kernel
def _linear_rows(xr, ids, chains, a, b, width, evenodd, order):
    """Case 5 of exact.py's notes restricted to what needs no vertex, for
    entries xr[a:b] of chains ids[a:b] that all run through the whole
    height of the rows: sorted by x (by insertion from chain order, nearly
    x order for most big paths; by np.argsort past a few moves an entry),
    their x ranges meet at most in points, and in each group (entries
    sharing pixel columns, as exact.py groups them) the windings take
    values where the fill rule is linear.  Then every horizontal line meets
    the chains in that one order, so each pixel holds only its group's
    windings and accumulation is exact.  False is no verdict."""
    budget = 4 * (b - a) + 16
    for i in range(a, b):
        key = xr[i, 0]
        k = i - 1
        while k >= a and budget >= 0 and xr[order[k], 0] > key:
            order[k + 1] = order[k]
            k -= 1
            budget -= 1
        order[k + 1] = i
    if budget < 0:
        by_x = np.argsort(xr[a:b, 0], kind="mergesort")
        for i in range(b - a):
            order[a + i] = a + by_x[i]
    wind = 0.0
    i = a
    while i < b:
        low = wind
        high = wind
        col1 = -1.0
        prev = -1
        while i < b and (prev < 0 or _column(xr[order[i], 0], width) <= col1):
            e = order[i]
            if prev >= 0 and xr[e, 0] < xr[prev, 1]:
                return False  # x ranges overlap: they may cross
            col1 = max(col1, _column(xr[e, 1], width))
            wind += chains[ids[e], 4]
            low = min(low, wind)
            high = max(high, wind)
            prev = e
            i += 1
        if not _linear_between(low, high, evenodd):
            return False
    return True


@kernel
def slice_fixes(verts, chains, extent, act, width, s, t, evenodd):
    """The correction cells of exact.overlap_fixes in rows [s, t), which
    only the chains ``act`` reach.

    Each row is first screened (_linear_rows on its entries' x ranges, a
    few comparisons an entry); only the rows it cannot clear go through
    exact.py's pass, which costs several times more an entry."""
    k = act.shape[0]
    row_start = np.zeros(t - s + 1, dtype=np.int64)
    for u in range(k):
        a, b = _chain_rows(extent, act[u], s, t)
        for r in range(a, b + 1):
            row_start[r - s + 1] += 1
    for r in range(t - s):
        row_start[r + 1] += row_start[r]
    n = row_start[t - s]
    xr = np.empty((n, 2))
    ids = np.empty(n, dtype=np.int64)
    fill = row_start[:-1].copy()
    for u in range(k):
        c = act[u]
        a, b = _chain_rows(extent, c, s, t)
        for r in range(a, b + 1):
            xr[fill[r - s], 0] = math.inf
            xr[fill[r - s], 1] = -math.inf
            ids[fill[r - s]] = c
        _chain_ranges(verts, chains, c, s, t, fill, xr)
        for r in range(a, b + 1):
            fill[r - s] += 1
    order = np.empty(n, dtype=np.int64)
    fixes = np.empty((0, 4))
    m = 0
    r = 0
    while r < t - s:
        if _row_clear(xr, ids, extent, chains, row_start, r, s, width, evenodd, order):
            r += 1
            continue
        run_end = r + 1  # rows [r, run_end) are resolved; clear rows in gaps cost little
        e = r + 1
        while e < t - s and e < run_end + RUN_GAP:
            if not _row_clear(xr, ids, extent, chains, row_start, e, s, width, evenodd, order):
                run_end = e + 1
            e += 1
        fixes, m = _run_fixes(verts, chains, extent, act, width, s + r, s + run_end, evenodd,
                              fixes, m)
        r = run_end
    return fixes[:m]


@kernel
def _row_clear(xr, ids, extent, chains, row_start, r, s, width, evenodd, order):
    """_linear_rows for row s + r of slice_fixes' entries, when every chain
    there runs through the whole row."""
    a, b = row_start[r], row_start[r + 1]
    row = s + r
    for e in range(a, b):
        if not (extent[ids[e], 0] <= row and extent[ids[e], 1] >= row + 1.0):
            return False  # ends inside the row
    return _linear_rows(xr, ids, chains, a, b, width, evenodd, order)


@kernel
def _chain_ranges(verts, chains, c, s, t, fill, xr):
    """Widen xr[fill[row - s]] to chain c's x range in each row of [s, t),
    row by row as exact.chain_entries cuts its edges (from the first edge
    that can reach s, to the first past t)."""
    a = chains[c, 0]
    m = chains[c, 1]
    down = chains[c, 4] > 0
    j = _first_edge(verts, chains, c, float(s), float(t))
    q = a + (chains[c, 2] + j) % m
    for _ in range(j, chains[c, 3]):  # edge from vertex p to q
        p = q
        q = p + 1 if p + 1 < a + m else a
        x0, y0, x1, y1 = verts[p, 0], verts[p, 1], verts[q, 0], verts[q, 1]
        if (y0 > t) if down else (y0 < s):
            break
        if y0 == y1:  # horizontal: its row, unless on a row boundary (then in neither)
            if s <= y0 < t and y0 != math.floor(y0):
                i = fill[int(math.floor(y0)) - s]
                xr[i, 0] = min(xr[i, 0], min(x0, x1))
                xr[i, 1] = max(xr[i, 1], max(x0, x1))
            continue
        ylo = max(min(y0, y1), s)
        yhi = min(max(y0, y1), t)
        if yhi <= ylo:
            continue
        for row in range(int(math.floor(ylo)), int(math.ceil(yhi))):
            xa = _x_at(x0, y0, x1, y1, max(ylo, row))
            xb = _x_at(x0, y0, x1, y1, min(yhi, row + 1.0))
            i = fill[row - s]
            xr[i, 0] = min(xr[i, 0], min(xa, xb))
            xr[i, 1] = max(xr[i, 1], max(xa, xb))


@kernel
def _run_fixes(verts, chains, extent, act, width, s, t, evenodd, fixes, m):
    """Append exact.overlap_fixes' cells of rows [s, t) to fixes[:m]: its
    pass over the chains of ``act`` that reach those rows (the others have
    no entry there).  Returns (fixes, m)."""
    keep = np.empty(act.shape[0], dtype=np.int64)
    k = _reaching(chains, extent, act, s, t, keep)
    got = chain_fixes(verts, chains[keep[:k]], width, float(s), float(t), evenodd)
    if m + got.shape[0] > fixes.shape[0]:
        grown = np.empty((2 * (m + got.shape[0]), 4))
        grown[:m] = fixes[:m]
        fixes = grown
    fixes[m:m + got.shape[0]] = got
    return fixes, m + got.shape[0]
