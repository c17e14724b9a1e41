"""Scan conversion stage: a path in device space to coverage spans.

Checks and dispatch around kernels/flatten.py and kernels/scan.py.  The
result is a list of spans, (row, x0, x1) with one coverage value each, in
[0, 1]; nothing here touches pixels.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from .flatten import check_tolerance
from .kernels import fill as _fill
from .kernels.paint import point_box
from .path import Path

FILL_RULES = ("nonzero", "evenodd")

#: Largest coordinate magnitude accepted in device space.  Beyond 2^50 a
#: float64 no longer resolves 1/16 pixel, so nothing meaningful can be drawn
#: there; refusing such input keeps every kernel computation finite.
MAX_COORDINATE = 1e15

def check_fill_rule(fill_rule: str) -> bool:
    """True for even-odd, False for nonzero; ValueError otherwise."""
    if fill_rule not in FILL_RULES:
        raise ValueError(f"fill_rule must be 'nonzero' or 'evenodd', got {fill_rule!r}")
    return fill_rule == "evenodd"


def _read_only(array: np.ndarray, dtype) -> np.ndarray:
    if (type(array) is np.ndarray and array.dtype == dtype and not array.flags.writeable
            and array.flags.c_contiguous):
        return array  # what Path keeps: no new view per call
    view = np.ascontiguousarray(array, dtype=dtype).view()
    view.flags.writeable = False
    return view


def path_arrays(path, where: str) -> tuple[np.ndarray, np.ndarray]:
    """A path's (verbs, points) as the kernels take them.

    Always read-only contiguous views: numba compiles one specialisation per
    argument type, and writable and read-only arrays are different types, so
    handing the kernels a mix would compile the whole pipeline twice (tens
    of seconds each on a cold cache).
    """
    if type(path) is Path:  # its arrays are always read-only, C-contiguous, uint8 / float64
        return path.verbs, path.points
    try:
        verbs, points = path.verbs, path.points
    except AttributeError:
        raise TypeError(f"{where}: expected a bezraster.Path, got {type(path).__name__}") from None
    return _read_only(verbs, np.uint8), _read_only(points, np.float64)


class Checked(NamedTuple):
    """A path's arrays as the kernels take them (path_arrays), and what was
    checked of them: ``bad`` is the first point not finite or beyond
    MAX_COORDINATE, or -1; then ``box`` (x0, y0, x1, y1) bounds the points."""
    verbs: np.ndarray
    points: np.ndarray
    bad: int
    box: tuple


def checked_arrays(path, where: str) -> Checked:
    """path_arrays and the check of its points, kept on a Path until it
    changes (its arrays are read-only), so that drawing a path again costs
    an attribute read, not a pass over its points."""
    try:
        cached = path._checked
    except AttributeError:  # not a Path (or one unpickled: not checked yet)
        cached = None
    if cached is not None:
        return cached
    verbs, points = path_arrays(path, where)
    bad, x0, y0, x1, y1 = point_box(points, MAX_COORDINATE)
    cached = Checked(verbs, points, int(bad), (float(x0), float(y0), float(x1), float(y1)))
    if isinstance(path, Path):
        path._checked = cached
    return cached


def outside_box(box: tuple, width: float, height: float) -> bool:
    """True when control points bounded by ``box`` leave nothing on a
    width x height raster: all on one side of it (left of it too, where a
    closed contour's crossings cancel in every row)."""
    return box[0] >= width or box[1] >= height or box[2] <= 0.0 or box[3] <= 0.0


def bad_point_error(points: np.ndarray, i: int, where: str) -> ValueError:
    """The error for point i, found non-finite or out of range."""
    x, y = (float(v) for v in points[i])
    why = "is not finite" if not np.isfinite(points[i]).all() else \
        f"is beyond the supported range of ±{MAX_COORDINATE:g}"
    return ValueError(f"{where}: path point {i} ({x!r}, {y!r}) {why}")


def check_device_points(points: np.ndarray, where: str) -> None:
    """Raise ValueError naming the first non-finite or out-of-range point."""
    i = _fill.first_bad_point(points, MAX_COORDINATE)
    if i >= 0:
        raise bad_point_error(points, i, where)


def fill_spans(verbs: np.ndarray, points: np.ndarray, width: int, height: int,
               evenodd: bool, antialias: bool, tolerance: float):
    """Coverage spans of a filled path: (positions (m, 3) int64, coverage (m,)).

    ``verbs``/``points`` as in bezraster.path, already in device space and
    checked.  Each contour is closed implicitly.
    """
    pos, cov, _ = _fill.path_spans(verbs, points, float(width), float(height), tolerance,
                                   evenodd, antialias, np.zeros(0))
    return pos, cov


def coverage_mask(path, width: int, height: int, fill_rule: str = "nonzero",
                  antialias: bool = True, tolerance: float | None = None) -> np.ndarray:
    """Float (height, width) coverage in [0, 1] of a filled path.

    For tests, oracles and users who want the mask itself; drawing goes
    through Canvas.fill, which never builds a canvas-sized mask.
    """
    evenodd = check_fill_rule(fill_rule)
    tol = check_tolerance(tolerance)
    verbs, points = path_arrays(path, "coverage_mask")
    check_device_points(points, "coverage_mask")
    pos, cov = fill_spans(verbs, points, int(width), int(height), evenodd,
                          bool(antialias), tol)
    mask = np.zeros((int(height), int(width)))
    for (row, x0, x1), c in zip(pos, cov):
        mask[row, x0:x1] = c
    return mask


def check_device_reach(points, plan, where: str) -> None:
    """Refuse a transformed stroke whose outline would leave the supported
    coordinate range (the user points themselves are checked by the kernel)."""
    if not np.isfinite(points).all():
        return  # the kernel names the bad point
    a, b, c, d, e, f = plan.matrix
    lo, hi = points.min(axis=0), points.max(axis=0)
    corners = np.array([(x, y) for x in (lo[0], hi[0]) for y in (lo[1], hi[1])])
    with np.errstate(over="ignore", invalid="ignore"):
        xs = a * corners[:, 0] + c * corners[:, 1] + e
        ys = b * corners[:, 0] + d * corners[:, 1] + f
        reach = np.abs(plan.matrix[:4]).sum() * (plan.radius + 1.0)
        extent = max(np.abs(xs).max(), np.abs(ys).max()) + reach
    if not extent <= MAX_COORDINATE:
        raise ValueError(f"{where}: the transformed stroke reaches {extent:.3g} px, beyond the "
                         f"supported range of ±{MAX_COORDINATE:g}")
