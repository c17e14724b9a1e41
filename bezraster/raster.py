"""Scan conversion stage: a path in device space to coverage spans.

Checks and dispatch around kernels/flatten.py and kernels/scan.py.  The
result is a list of spans, (row, x0, x1) with one coverage value each, in
[0, 1]; nothing here touches pixels.
"""

from __future__ import annotations

import numpy as np

from .flatten import check_tolerance, flatten_path
from .kernels import scan as _scan

FILL_RULES = ("nonzero", "evenodd")

#: Largest coordinate magnitude accepted in device space.  Beyond 2^50 a
#: float64 no longer resolves 1/16 pixel, so nothing meaningful can be drawn
#: there; refusing such input keeps every kernel computation finite.
MAX_COORDINATE = 1e15

#: How far outside the canvas curves are still subdivided finely (pixels).
#: Zero would do for exactness (see kernels/flatten.py); a margin keeps
#: pieces that graze an edge from being reduced to chords by rounding.
_CULL_MARGIN = 1.0


def check_fill_rule(fill_rule: str) -> bool:
    """True for even-odd, False for nonzero; ValueError otherwise."""
    if fill_rule not in FILL_RULES:
        raise ValueError(f"fill_rule must be 'nonzero' or 'evenodd', got {fill_rule!r}")
    return fill_rule == "evenodd"


def check_device_points(points: np.ndarray, where: str) -> None:
    """Raise ValueError naming the first non-finite or out-of-range point."""
    if points.size == 0:
        return
    bad = ~(np.abs(points) <= MAX_COORDINATE)  # catches NaN too
    if bad.any():
        i = int(np.nonzero(bad.any(axis=1))[0][0])
        x, y = points[i]
        why = "is not finite" if not np.isfinite(points[i]).all() else \
            f"is beyond the supported range of ±{MAX_COORDINATE:g}"
        raise ValueError(f"{where}: path point {i} ({x!r}, {y!r}) {why}")


def fill_spans(verbs: np.ndarray, points: np.ndarray, width: int, height: int,
               evenodd: bool, antialias: bool, tolerance: float):
    """Coverage spans of a filled path: (positions (m, 3) int64, coverage (m,)).

    ``verbs``/``points`` as in bezraster.path, already in device space and
    checked.  Each contour is closed implicitly.
    """
    clip = (-_CULL_MARGIN, -_CULL_MARGIN, width + _CULL_MARGIN, height + _CULL_MARGIN)
    verts, starts = flatten_path(verbs, points, tolerance, clip)
    cells = _scan.polylines_to_cells(verts, starts, float(width), float(height), antialias)
    order, row_start, first_row = _scan.cells_by_row(cells)
    return _scan.sweep(cells, order, row_start, first_row, float(width), evenodd)


def coverage_mask(path, width: int, height: int, fill_rule: str = "nonzero",
                  antialias: bool = True, tolerance: float | None = None) -> np.ndarray:
    """Float (height, width) coverage in [0, 1] of a filled path.

    For tests, oracles and users who want the mask itself; drawing goes
    through Canvas.fill, which never builds a canvas-sized mask.
    """
    evenodd = check_fill_rule(fill_rule)
    tol = check_tolerance(tolerance)
    points = np.ascontiguousarray(path.points, dtype=np.float64)
    check_device_points(points, "coverage_mask")
    pos, cov = fill_spans(path.verbs, points, int(width), int(height), evenodd,
                          bool(antialias), tol)
    mask = np.zeros((int(height), int(width)))
    for (row, x0, x1), c in zip(pos, cov):
        mask[row, x0:x1] = c
    return mask
