"""The fill pipeline as one kernel: check, flatten, scan, sweep, composite.

Each stage is its own kernel module with a narrow interface (polylines,
cells, spans); this module only chains them, so that drawing one path costs
one call from Python.  Per-call overhead matters: text and short strokes
are thousands of small paths.
"""

from __future__ import annotations

import numpy as np

from ._jit import kernel
from .composite import composite_spans
from .flatten import flatten_path_sized
from .scan import cells_to_spans, polylines_to_cells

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
    verts, starts = flatten_path_sized(verbs, points, tol, clip)
    cells = polylines_to_cells(verts, starts, width, height, antialias)
    return cells_to_spans(cells, width, evenodd, scratch)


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
