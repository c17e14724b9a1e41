"""The fill and stroke pipelines as kernels: check, flatten, (dash, stroke),
scan, sweep, composite.

Each stage is its own kernel module with a narrow interface (polylines,
cells, spans); this module only chains them, so that drawing one path costs
one call from Python.  Per-call overhead matters: text and short strokes
are thousands of small paths.
"""

from __future__ import annotations

import numpy as np

from ._jit import kernel
from .bands import BAND_CELLS, banded_spans
from .composite import composite_spans
from .dash import dash_count, dash_polylines
from .exact import resolve_overlaps
from .flatten import (_STACK, OVERFLOW, estimate_vertices, fill_flatten, fill_flatten_into,
                      flatten_path_measured, hairline_axes)
from .outline import (REFUSED_CENTRE, REFUSED_DASHES, REFUSED_OUTLINE, bounded_outline,
                      bounded_pen, covering_piece, shed_outside)
from .scan import (cell_bound, cells_by_row, cells_from, cells_of, cells_to_spans, dense_extent,
                   sweep, sweep_composite, without_left_polylines)

#: How far outside the canvas curves are still subdivided finely (pixels).
#: Zero would do for exactness (see flatten.py); a margin keeps pieces that
#: graze an edge from being reduced to chords by rounding.
CULL_MARGIN = 1.0


@kernel
def first_bad_point(points, limit):
    """Index of the first point with a coordinate not within ±limit (NaN
    included), or -1."""
    for i in range(points.shape[0]):
        x = points[i, 0]
        y = points[i, 1]
        if not (abs(x) <= limit and abs(y) <= limit):
            return i
    return -1


@kernel
def path_spans(verbs, points, width, height, tol, evenodd, antialias, scratch):
    """Coverage spans of a filled path (see scan.sweep for the layout).

    Returns (positions, coverage, scratch); see scan.sweep_dense for the
    scratch buffer.
    """
    verts, starts = fill_polylines(verbs, points, width, height, tol)
    return draw_polygons(verts, starts, width, height, evenodd, antialias,
                         np.zeros((1, 1), dtype=np.uint32), 0, True, scratch)


@kernel(inline=True)
def fill_polylines(verbs, points, width, height, tol):
    """The flattened contours of a path to fill (culled to the canvas)."""
    clip = np.array([-CULL_MARGIN, -CULL_MARGIN, width + CULL_MARGIN, height + CULL_MARGIN])
    return fill_flatten(verbs, points, tol, clip)


@kernel(inline=True)
def draw_polygons(verts, starts, width, height, evenodd, antialias, pixels, color, collect,
                  scratch):
    """Scan-convert closed polylines and composite their spans into
    ``pixels`` (collect False: returns no spans) or return them (collect
    True): (positions, coverage, scratch).  Paths of more than BAND_CELLS
    cells are converted in bands (kernels/bands.py), with the same exact
    overlap corrections, a band at a time."""
    verts, starts = without_left_polylines(verts, starts)
    bound = cell_bound(verts, starts, width, height)
    if bound > BAND_CELLS:
        return banded_spans(verts, starts, width, height, evenodd, antialias, bound, 0, 0,
                            pixels, color, collect, scratch)
    cells = cells_of(verts, starts, width, height, antialias, bound)
    pos, cov, scratch = resolved_spans(verts, starts, cells, width, height, evenodd, antialias,
                                       scratch)
    if collect:
        return pos, cov, scratch
    composite_spans(pixels, pos, cov, color)
    return pos[:0], cov[:0], scratch


@kernel(inline=True)
def resolved_spans(verts, starts, cells, width, height, evenodd, antialias, scratch):
    """Spans of the accumulated cells, corrected where parts of the path
    overlap so that every pixel gets the exact area of the filled region
    (kernels/exact.py)."""
    if antialias:
        cells = resolve_overlaps(verts, starts, cells, width, height, evenodd)
    pos, cov, scratch, _ = cells_to_spans(cells, width, evenodd, scratch)
    return pos, cov, scratch


@kernel
def fill_path(pixels, verbs, points, limit, tol, evenodd, antialias, color, scratch):
    """Fill a path into ``pixels`` (H, W) uint32 premultiplied.

    Returns (bad, scratch): bad is -1, or the index of the first point beyond
    ±limit (then nothing is drawn); scratch as in scan.sweep_dense.
    """
    bad = first_bad_point(points, limit)
    if bad >= 0:
        return bad, scratch
    width = float(pixels.shape[1])
    height = float(pixels.shape[0])
    verts, starts = fill_polylines(verbs, points, width, height, tol)
    _, _, scratch = draw_polygons(verts, starts, width, height, evenodd, antialias, pixels,
                                  color, False, scratch)
    return -1, scratch


@kernel
def fill_checked(pixels, verbs, points, tol, evenodd, antialias, color, scratch):
    """fill_path for points already checked (raster.checked_arrays).

    Returns the size of the larger scratch buffer the fill used, or 0 when
    ``scratch`` served: the caller allocates it for next time.  Returning
    the buffer itself would box an array on every call (about 0.5 us, a
    tenth of a small glyph's fill)."""
    width = float(pixels.shape[1])
    height = float(pixels.shape[0])
    # Sized by the Wang estimate: a fixed first buffer made scene (a)'s
    # splines, 84 of 200 over 256 vertices, flatten twice (+10%, measured).
    pool = new_pool(estimate_vertices(verbs, points, tol), verbs.shape[0], 0)
    used, pool = fill_pooled(verbs, points, width, height, tol, evenodd, antialias, pixels,
                             color, scratch, pool)
    return used.shape[0] if used.shape[0] > scratch.shape[0] else 0


#: fill_batch flattens into this many vertices first; a path that needs
#: more stops when they are full (so at most this many are made in vain)
#: and is flattened again into a buffer of its Wang estimate or more, kept
#: for the paths after it.
FIRST_VERTICES = 256


@kernel
def new_pool(vertices, verbs, cells):
    """The work buffers of fill_pooled, for paths of up to ``vertices``
    flattened vertices, ``verbs`` verbs and ``cells`` cells: (vertices (v,
    2), contour starts, flags, flatten's work and stack, cells (c, 4))."""
    return (np.empty((vertices, 2)), np.empty(verbs + 1, dtype=np.int64),
            np.empty(vertices + verbs + 1, dtype=np.uint8), np.empty((3, 4)),
            np.empty((_STACK, 10)), np.empty((cells, 4)))


@kernel(inline=True)
def fill_pooled(verbs, points, width, height, tol, evenodd, antialias, pixels, color,
                scratch, pool):
    """fill_checked's work, the same pixels, in the buffers of ``pool``
    (new_pool), grown when a path needs more: fill_batch keeps them across
    its paths, so a glyph allocates only what the exact overlap pass does,
    and its spans are composited as the dense sweep finds them (a dozen
    allocations and a pass saved: about a micro-second of a 13 px glyph's
    ten, docs/measurements.md).  Returns (scratch used, pool)."""
    out, starts, flags, work, stack, cells = pool
    if starts.shape[0] < verbs.shape[0] + 1:
        starts = np.empty(2 * verbs.shape[0] + 1, dtype=np.int64)
    clip = (-CULL_MARGIN, -CULL_MARGIN, width + CULL_MARGIN, height + CULL_MARGIN)
    while True:
        if flags.shape[0] < out.shape[0] + verbs.shape[0] + 1:
            flags = np.empty(out.shape[0] + starts.shape[0], dtype=np.uint8)
        n, n_contours = fill_flatten_into(verbs, points, tol, clip, out, starts, flags, work,
                                          stack)
        if n != OVERFLOW:
            break
        out = np.empty((max(4 * out.shape[0], estimate_vertices(verbs, points, tol)), 2))
    verts, vstarts = without_left_polylines(out[:n], starts[:n_contours + 1])
    scratch, cells = composite_polygons(verts, vstarts, width, height, evenodd, antialias,
                                        pixels, color, scratch, cells)
    return scratch, (out, starts, flags, work, stack, cells)


@kernel(inline=True)
def composite_polygons(verts, vstarts, width, height, evenodd, antialias, pixels, color,
                       scratch, cells):
    """draw_polygons's pixels without its spans array: the cells are made in
    ``cells`` (grown when too small) and, when dense, composited as the sweep
    finds them (scan.sweep_composite).  Returns (scratch used, cells)."""
    bound = cell_bound(verts, vstarts, width, height)
    if bound > BAND_CELLS:
        _, _, scratch = banded_spans(verts, vstarts, width, height, evenodd, antialias, bound,
                                     0, 0, pixels, color, False, scratch)
        return scratch, cells
    if cells.shape[0] < bound:
        cells = np.empty((max(bound, 2 * cells.shape[0]), 4))
    k, _, _ = cells_from(verts, vstarts, 0, 0, width, height, antialias, cells, 0, bound, 0.0,
                         height)
    made = cells[:k]
    if antialias:
        made = resolve_overlaps(verts, vstarts, made, width, height, evenodd)
    dense, extent = dense_extent(made)
    if dense:
        return sweep_composite(made, extent, width, evenodd, scratch, pixels, color), cells
    order, row_start, first_row = cells_by_row(made)
    pos, cov, _ = sweep(made, order, row_start, first_row, width, evenodd)
    composite_spans(pixels, pos, cov, color)
    return scratch, cells


@kernel
def fill_batch(pixels, verbs, points, verb_starts, colors, flags, limit, tol, scratch):
    """fill_path for many paths in turn, in one call: path k is
    verbs[verb_starts[k]:verb_starts[k + 1]] with the points they consume,
    filled with colors[k]; bit 0 of flags[k] asks for even-odd, bit 1 for
    anti-aliasing.  Each path is drawn by the same kernels on the same
    pixels in the same order as one call each would, so the result is the
    same to the bit; their work buffers are kept from path to path
    (fill_pooled).

    Returns (bad, wanted): bad is -1, or the index in ``points`` of the
    first point beyond ±limit (then nothing is drawn); wanted as
    fill_checked returns it."""
    bad = first_bad_point(points, limit)
    if bad >= 0:
        return bad, 0
    width = float(pixels.shape[1])
    height = float(pixels.shape[0])
    wanted = 0
    p0 = 0
    pool = new_pool(FIRST_VERTICES, 64, 512)
    for k in range(colors.shape[0]):
        v = verbs[verb_starts[k]:verb_starts[k + 1]]
        p1 = p0
        for verb in v:  # MOVE and LINE take one point, CLOSE none, degree d d
            p1 += 0 if verb == 255 else max(int(verb), 1)
        if v.shape[0] == 0:
            continue
        used, pool = fill_pooled(v, points[p0:p1], width, height, tol, (flags[k] & 1) != 0,
                                 (flags[k] & 2) != 0, pixels, colors[k], scratch, pool)
        p0 = p1
        if used.shape[0] > scratch.shape[0]:
            scratch = used  # left all zero: the next path accumulates in it
            wanted = used.shape[0]
    return -1, wanted


@kernel
def _map_points(verts, matrix):
    """verts mapped by the affine matrix (a, b, c, d, e, f), in place."""
    a, b, c, d, e, f = matrix[0], matrix[1], matrix[2], matrix[3], matrix[4], matrix[5]
    for i in range(verts.shape[0]):
        x = verts[i, 0]
        y = verts[i, 1]
        verts[i, 0] = a * x + c * y + e
        verts[i, 1] = b * x + d * y + f
    return verts


@kernel(inline=True)
def stroke_outline(verbs, points, tol, clip, r, join, cap, miter_limit, pattern, phase,
                   max_dashes, hairline, extend, matrix, budget, corners):
    """Outline polygons of a stroked path, in device space.

    The path is flattened, dashed and stroked in user space (so the pen is
    transformed with the path), then mapped by ``matrix``; hairlines are
    made in device space.  Returns (vertices, contour_starts, refused,
    amount): refused is 0, or a code of kernels/outline.py (nothing built):
    REFUSED_DASHES when the pattern would make more than ``max_dashes``
    dashes (amount: how many), REFUSED_CENTRE or REFUSED_OUTLINE when the
    centre line or the outline would be over ``budget`` vertices (amount:
    at least how many).  ``corners``: the canvas's corners in user space,
    to bound pens far wider than it (kernels/outline.py), or none; when one
    piece holds them all, the outline is their box.
    """
    # Caps and corner joins are built on the curves' true end tangents (data
    # beside the points); a hairline has neither (Skia draws its segments,
    # chords included, as they come), and its curves are cut where the
    # device-space minor axis switches.  Culled pieces keep their arc
    # lengths for the dashes (kernels/dash.py).
    dashed = pattern.shape[0] > 0
    axes = hairline_axes(matrix) if hairline else np.zeros((0, 2))
    verts, starts, corner, closed, tangent, lengths, ok = flatten_path_measured(
        verbs, points, tol, clip, not hairline, axes, dashed, budget // 2)
    if not ok:
        return np.empty((0, 2)), np.zeros(1, dtype=np.int64), REFUSED_CENTRE, budget // 2 + 1.0
    begin = starts[:-1]
    end = starts[1:]
    if dashed:
        dashes = dash_count(verts, starts, closed, pattern, lengths)
        if dashes > max_dashes:
            return np.empty((0, 2)), np.zeros(1, dtype=np.int64), REFUSED_DASHES, dashes
        verts, corner, tangent, begin, end = dash_polylines(verts, starts, corner, tangent,
                                                            closed, pattern, phase, dashes,
                                                            lengths)
        closed = np.zeros(begin.shape[0], dtype=np.uint8)
        if verts.shape[0] > budget // 2:
            return (np.empty((0, 2)), np.zeros(1, dtype=np.int64), REFUSED_CENTRE,
                    float(verts.shape[0]))
    if hairline:
        verts = _map_points(verts.copy(), matrix)
    else:
        r = bounded_pen(points, corners, verts, corner, begin, end, closed, r, join,
                        miter_limit, tol)
        if covering_piece(verts, tangent, begin, end, r, join, cap, corners):
            return _map_points(_corner_box(corners), matrix), np.array([0, 4]), 0, 0.0
    outline, ostarts, over = bounded_outline(verts, corner, tangent, begin, end, closed, r,
                                             join, cap, miter_limit, tol, hairline, extend,
                                             budget)
    if over > 0:
        return outline, ostarts, REFUSED_OUTLINE, float(over)
    if hairline:
        return outline, ostarts, 0, 0.0
    return _map_points(outline, matrix), ostarts, 0, 0.0


@kernel
def _corner_box(corners):
    """The canvas's box as a polygon from its corners in stroke.py's order
    (x0 y0, x0 y1, x1 y0, x1 y1): a stroke that covers it all (covering_piece)."""
    box = np.empty((4, 2))
    for k in range(4):
        c = k if k < 2 else 5 - k
        box[k, 0] = corners[c, 0]
        box[k, 1] = corners[c, 1]
    return box


@kernel
def stroke_path(pixels, verbs, points, limit, tol, clip, r, join, cap, miter_limit,
                pattern, phase, max_dashes, hairline, extend, matrix, budget, corners,
                antialias, color, scratch):
    """Stroke a path into ``pixels`` (see stroke_outline and fill_path).

    Returns (bad, refused, amount, scratch): bad as in fill_path; refused
    and amount as in stroke_outline (when refused, nothing is drawn).
    """
    bad = first_bad_point(points, limit)
    if bad >= 0:
        return bad, 0, 0.0, scratch
    outline, starts, refused, amount = stroke_outline(verbs, points, tol, clip, r, join, cap,
                                                      miter_limit, pattern, phase, max_dashes,
                                                      hairline, extend, matrix, budget,
                                                      corners)
    if refused:
        return -1, refused, amount, scratch
    width = float(pixels.shape[1])
    height = float(pixels.shape[0])
    outline, starts = shed_outside(outline, starts, width, height)
    # Parts of an outline often overlap (subpaths, dashes, loops): where they
    # do inside a pixel, accumulation would add their areas (resolved_spans).
    # Composited as fill_pooled does (no spans array when the cells are dense).
    outline, starts = without_left_polylines(outline, starts)
    scratch, _ = composite_polygons(outline, starts, width, height, False, antialias, pixels,
                                    color, scratch, np.empty((0, 4)))
    return -1, 0, 0.0, scratch


#: The layout of stroke_checked's ``pen`` array (stroke.py's stroke_call
#: builds it once per pen, canvas and transform).
PEN_LIMIT, PEN_TOL, PEN_CLIP, PEN_R, PEN_JOIN, PEN_CAP, PEN_MITER = 0, 1, 2, 6, 7, 8, 9
PEN_PHASE, PEN_MAX_DASHES, PEN_HAIRLINE, PEN_EXTEND, PEN_MATRIX = 10, 11, 12, 13, 14
PEN_BUDGET, PEN_ANTIALIAS, PEN_CORNERS, PEN_SIZE = 20, 21, 22, 30


@kernel
def stroke_checked(pixels, verbs, points, pen, pattern, color, scratch):
    """stroke_path with its pen, plan and limits in one float array (the
    PEN_ layout): one Python call passes 7 arguments instead of 21, since
    the dispatcher types each one (about 0.3 us a scalar, more an array),
    and returns the scratch size wanted (as fill_checked does) rather than
    boxing the buffer.  Returns (bad, refused, amount, wanted)."""
    clip = pen[PEN_CLIP:PEN_CLIP + 4].copy()
    matrix = pen[PEN_MATRIX:PEN_MATRIX + 6].copy()
    corners = pen[PEN_CORNERS:PEN_CORNERS + 8].copy().reshape((4, 2))
    bad, refused, amount, used = stroke_path(
        pixels, verbs, points, pen[PEN_LIMIT], pen[PEN_TOL], clip, pen[PEN_R],
        int(pen[PEN_JOIN]), int(pen[PEN_CAP]), pen[PEN_MITER], pattern, pen[PEN_PHASE],
        pen[PEN_MAX_DASHES], pen[PEN_HAIRLINE] != 0.0, pen[PEN_EXTEND], matrix,
        int(pen[PEN_BUDGET]), corners, pen[PEN_ANTIALIAS] != 0.0, color, scratch)
    return bad, refused, amount, used.shape[0] if used.shape[0] > scratch.shape[0] else 0
