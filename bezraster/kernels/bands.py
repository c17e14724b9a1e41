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

The exact overlap cut (fill.resolved_spans) is only ever used for paths of
at most ``keep`` cells (fill.EXACT_MAX_CELLS): so while a banded path has
made no more than that, its cells are kept rather than accumulated, and if
it ends there they are handed back, to go through resolved_spans as a
one-pass path's cells would.  Once it makes more, the kept cells are drawn
and the rest streams.
"""

from __future__ import annotations

import math

import numpy as np

from ._jit import kernel
from .composite import composite_spans
from .scan import accumulate, bounds, cells_from, cells_to_spans, sweep_row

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
def banded_spans(verts, starts, width, height, evenodd, antialias, keep, bound, band, pixels,
                 color, collect, scratch):
    """Scan-convert closed polylines band by band (see the module notes).

    ``bound``: the path's cell bound; ``band``: rows per band, or 0 for
    band_rows' choice.  Returns (kept cells, done,
    positions, coverage, scratch).  When the
    path made at most ``keep`` cells, done is False, the cells are handed
    back and nothing was drawn.  Otherwise done is True and the spans were
    composited into ``pixels`` (collect False) or are returned (collect
    True).  ``scratch``: an all-zero float64 buffer, used when big enough
    and left all zero (see scan.sweep_dense).
    """
    c0, c1, first, end = cell_window(verts, width, height)
    w = c1 - c0 + 2
    if band <= 0:
        band = band_rows(end - first, w, bound, verts.shape[0])
    if scratch.shape[0] < band * w:
        scratch = np.zeros(band * w)
    slack = int(width) + 2 * band + 8  # the most cells one edge makes in a band
    chunk = np.empty((CHUNK_CELLS + slack, 4))
    kept = np.empty((keep, 4))
    n_kept = 0
    streaming = False
    out_pos = np.empty((0, 3), dtype=np.int64)
    out_cov = np.empty(0)
    m = 0
    row_pos = np.empty((w + 2, 3), dtype=np.int64)
    row_cov = np.empty(w + 2)
    right = int(width)
    for lo in range(first, end, band):
        hi = min(lo + band, end)
        band_start = n_kept  # kept cells before this are of earlier bands
        n, c, i = cells_from(verts, starts, 0, 0, width, height, antialias, chunk, 0,
                             CHUNK_CELLS, float(lo), float(hi))
        while c < starts.shape[0] - 1:  # a full chunk: flush it and go on
            n_kept, streaming, out_pos, out_cov, m = _flush(
                chunk, n, kept, n_kept, band_start, streaming, scratch, lo, c0, w, width,
                evenodd, pixels, color, collect, out_pos, out_cov, m)
            n, c, i = cells_from(verts, starts, c, i, width, height, antialias, chunk, 0,
                                 CHUNK_CELLS, float(lo), float(hi))
        n_kept, streaming, out_pos, out_cov, m = _flush(
            chunk, n, kept, n_kept, band_start, streaming, scratch, lo, c0, w, width, evenodd,
            pixels, color, collect, out_pos, out_cov, m)
        if not streaming:
            continue
        for r in range(lo, hi):
            k, _ = sweep_row(scratch[(r - lo) * w:(r - lo + 1) * w], r, c0, right, evenodd,
                             row_pos, row_cov, 0)
            out_pos, out_cov, m = emit_spans(row_pos[:k], row_cov[:k], pixels, color, collect,
                                             out_pos, out_cov, m)
    return kept[:n_kept], streaming, out_pos[:m], out_cov[:m], scratch


@kernel
def _flush(chunk, n, kept, n_kept, band_start, streaming, scratch, lo, c0, w, width, evenodd,
           pixels, color, collect, out_pos, out_cov, m):
    """Keep chunk[:n] while the path has made at most len(kept) cells, else
    add it into the band's buffer; on the first chunk that does not fit,
    draw the kept cells of earlier bands and move this band's kept cells
    into the buffer.  Returns (n_kept, streaming, out_pos, out_cov, m)."""
    if not streaming:
        if n_kept + n <= kept.shape[0]:
            kept[n_kept:n_kept + n] = chunk[:n]
            return n_kept + n, False, out_pos, out_cov, m
        if band_start > 0:
            pos, cov, _, _ = cells_to_spans(kept[:band_start], width, evenodd, scratch)
            out_pos, out_cov, m = emit_spans(pos, cov, pixels, color, collect, out_pos,
                                             out_cov, m)
        accumulate(kept[band_start:n_kept], n_kept - band_start, scratch, lo, c0, w)
        n_kept = 0
        streaming = True
    accumulate(chunk, n, scratch, lo, c0, w)
    return n_kept, streaming, out_pos, out_cov, m
