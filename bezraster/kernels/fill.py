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
from .composite import composite_spans
from .dash import dash_count, dash_polylines
from .exact import resolve_overlaps
from .flatten import flatten_path_hairline, flatten_path_sized, flatten_path_tangents
from .scan import cells_to_spans, polylines_to_cells
from .hairline import hairline_polylines_sized
from .stroke import stroke_polylines_sized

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
    clip = np.array([-CULL_MARGIN, -CULL_MARGIN, width + CULL_MARGIN, height + CULL_MARGIN])
    verts, starts, _, _ = flatten_path_sized(verbs, points, tol, clip)
    cells = polylines_to_cells(verts, starts, width, height, antialias)
    return resolved_spans(verts, starts, cells, width, height, evenodd, antialias, scratch)


@kernel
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
    pos, cov, scratch = path_spans(verbs, points, float(pixels.shape[1]),
                                   float(pixels.shape[0]), tol, evenodd, antialias, scratch)
    composite_spans(pixels, pos, cov, color)
    return -1, scratch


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


@kernel
def stroke_outline(verbs, points, tol, clip, r, join, cap, miter_limit, pattern, phase,
                   max_dashes, hairline, extend, matrix):
    """Outline polygons of a stroked path, in device space.

    The path is flattened, dashed and stroked in user space (so the pen is
    transformed with the path), then mapped by ``matrix``; hairlines are
    made in device space.  Returns (vertices, contour_starts, dashes): when
    the dash pattern would make more than ``max_dashes`` dashes nothing is
    built and ``dashes`` is that count, else it is 0.
    """
    # Caps and corner joins are built on the curves' true end tangents; a
    # hairline has neither (Skia draws its segments, chords included, as they come).
    if hairline:
        verts, starts, corner, closed = flatten_path_hairline(verbs, points, tol, clip, matrix)
        tangent = np.zeros((0, 4))
    else:
        verts, starts, corner, closed, tangent = flatten_path_tangents(verbs, points, tol, clip)
    begin = starts[:-1]
    end = starts[1:]
    if pattern.shape[0] > 0:
        dashes = dash_count(verts, starts, closed, pattern)
        if dashes > max_dashes:
            return np.empty((0, 2)), np.zeros(1, dtype=np.int64), dashes
        verts, corner, tangent, begin, end = dash_polylines(verts, starts, corner, tangent,
                                                            closed, pattern, phase, dashes)
        closed = np.zeros(begin.shape[0], dtype=np.uint8)
    if hairline:
        verts = _map_points(verts.copy(), matrix)
        outline, ostarts = hairline_polylines_sized(verts, begin, end, closed, extend)
        return outline, ostarts, 0.0
    outline, ostarts = stroke_polylines_sized(verts, corner, tangent, begin, end, closed, r,
                                              join, cap, miter_limit, tol)
    return _map_points(outline, matrix), ostarts, 0.0


@kernel
def stroke_path(pixels, verbs, points, limit, tol, clip, r, join, cap, miter_limit,
                pattern, phase, max_dashes, hairline, extend, matrix, antialias, color,
                scratch):
    """Stroke a path into ``pixels`` (see stroke_outline and fill_path).

    Returns (bad, dashes, scratch): bad as in fill_path; dashes > 0 when
    the dash pattern was refused (nothing drawn).
    """
    bad = first_bad_point(points, limit)
    if bad >= 0:
        return bad, 0.0, scratch
    outline, starts, dashes = stroke_outline(verbs, points, tol, clip, r, join, cap,
                                             miter_limit, pattern, phase, max_dashes,
                                             hairline, extend, matrix)
    if dashes > 0.0:
        return -1, dashes, scratch
    width = float(pixels.shape[1])
    height = float(pixels.shape[0])
    cells = polylines_to_cells(outline, starts, width, height, antialias)
    # Parts of an outline often overlap (subpaths, dashes, loops): where they
    # do inside a pixel, accumulation would add their areas.
    pos, cov, scratch = resolved_spans(outline, starts, cells, width, height, False,
                                       antialias, scratch)
    composite_spans(pixels, pos, cov, color)
    return -1, 0.0, scratch
