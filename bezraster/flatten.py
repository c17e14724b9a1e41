"""Flattening: Bezier curves and paths to polylines within a tolerance.

``tolerance`` is a distance in device pixels.  For polylines (flatten_curve,
flatten_path, strokes, dashes, hairlines) every point of the curve is
within ``tolerance`` of the polyline and every polyline vertex lies on the
curve.  For fills it bounds coverage instead: chords are moved to keep the
curve's area (kernels/flatten.py, "Fills"), and a moved chord may be
longer, with sagitta x length up to 4 x tolerance px^2 and sagitta up to
20 x tolerance, so that each pixel's area error stays below that of chords
within ``tolerance`` lying inside the curve (measured: docs/measurements.md).
The polygon filled is then within about 2/3 x 20 x tolerance of the curve
(0.13 px at the default), and within ``tolerance`` next to corners.

The default, DEFAULT_TOLERANCE, was chosen by measurement against the
exact-area oracle (see tests/oracle.py and the README): uncompensated
chords lie inside convex arcs, and the area lost per pixel of outline
measured about 0.55 * tolerance, while the segment count grows as
1 / sqrt(tolerance).  At 0.01 px the mean error on glyphs was 0.77/255
with such chords (target 2/255); with the fills' compensation it is about
0.37/255 with a third fewer vertices.

The subdivision itself (adaptive de Casteljau, never more pieces than
Wang's formula) is in kernels/flatten.py; this module checks inputs.
"""

from __future__ import annotations

import numpy as np

from .checks import number, number_array
from .kernels import flatten as _k

#: Default flatness tolerance in device pixels.
DEFAULT_TOLERANCE = 0.01

#: Smallest accepted tolerance: below this the segment count explodes
#: (it grows as 1/sqrt(tolerance)) for no visible gain in 8-bit output.
MIN_TOLERANCE = 1e-4

#: Largest accepted tolerance, in device pixels.  Past a few pixels no
#: rendering is a picture of its input any more: at 10 px a circle of
#: radius 20 is drawn as a square (800 of its 1257 px², measured), and
#: round caps and joins narrower than the tolerance become polygons; and
#: nothing is gained (pieces grow as 1/sqrt(tolerance), and are few by
#: then).  The stroker also merges centre-line points closer than a
#: thousandth of the tolerance, so at 10 px a stroke must be 0.01 px long
#: to be drawn whole (tests/test_input_meaning.py).
MAX_TOLERANCE = 10.0

_NO_CLIP = np.array([-np.inf, -np.inf, np.inf, np.inf])
_NO_LENGTHS = np.zeros(0)  # culled pieces are not measured (kernels/flatten.py)


def check_tolerance(tolerance: float | None) -> float:
    """Return the tolerance to use, DEFAULT_TOLERANCE for None (bezraster.checks
    says what is a number)."""
    if tolerance is None:
        return DEFAULT_TOLERANCE
    return number(tolerance, "tolerance", low=MIN_TOLERANCE, high=MAX_TOLERANCE,
                  rule=f"a number of device pixels >= {MIN_TOLERANCE:g} and "
                       f"<= {MAX_TOLERANCE:g}")


def check_points(points, where: str) -> np.ndarray:
    """Return ``points`` as a float64 (n, 2) array; raise naming a bad point."""
    arr = np.ascontiguousarray(number_array(points, "points", where))
    if arr.ndim != 2 or arr.shape[1] != 2:
        raise ValueError(f"{where}: points must have shape (n, 2), got {arr.shape}")
    bad = ~np.isfinite(arr)
    if bad.any():
        i = int(np.nonzero(bad.any(axis=1))[0][0])
        raise ValueError(f"{where}: point {i} ({arr[i, 0]!r}, {arr[i, 1]!r}) is not finite")
    return arr


def flatten_curve(control_points, tolerance: float | None = None) -> np.ndarray:
    """Polyline (n, 2) of one Bezier curve, from its first to last point."""
    ctrl = check_points(control_points, "flatten_curve")
    if ctrl.shape[0] < 2:
        raise ValueError("flatten_curve: a Bezier needs at least 2 control points")
    tol = check_tolerance(tolerance)
    size = 64
    while True:
        out = np.empty((size, 2))
        out[0] = ctrl[0]
        n = _k.flatten_bezier(ctrl[:, 0].copy(), ctrl[:, 1].copy(), tol, _NO_CLIP, out, 1,
                              _NO_LENGTHS)
        if n != _k.OVERFLOW:
            return out[:n].copy()
        size *= 4


def flatten_path(verbs: np.ndarray, points: np.ndarray, tolerance: float,
                 clip: tuple[float, float, float, float] | None = None, fill: bool = False):
    """Polylines of a path's contours: (vertices (n, 2), contour_starts).

    ``clip`` (xmin, ymin, xmax, ymax): pieces wholly beyond it are not
    subdivided (see kernels/flatten.py for why that is exact for filling).
    ``fill``: the polygons a fill draws (chords moved to keep the curve's
    area, see the module notes) instead of polylines with vertices on the
    curve.  Inputs must already be checked (finite points, valid verbs).
    """
    box = _NO_CLIP if clip is None else np.asarray(clip, dtype=np.float64)
    if fill:
        return _k.fill_flatten(verbs, points, tolerance, box)
    verts, starts, _, _ = _k.flatten_path_sized(verbs, points, tolerance, box)
    return verts, starts
