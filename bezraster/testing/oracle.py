"""Exact-area oracle: the true coverage of filled outlines in each pixel.

The one oracle of the project.  The tests (tests/test_oracle.py and the
fill, stroke, paint and icon checks), the golden generators (goldens/) and
``bezraster compare --oracle`` all measure against it.

Independence
------------
Nothing here uses bezraster's geometry code (only numpy and shapely): a path
is given as the raw verb/point arrays of the ``bezraster.path`` format (or as
a skia.Path, through ``skia_path_rings``), curves are sampled with the
Bernstein sum written out in numpy, the fill rule is resolved by shapely and
a ray-crossing count, and areas come from shapely (GEOS).  The only shared
input is the outline itself.

Method
------
1. Rings.  Each segment of degree d is sampled at n + 1 uniform parameters.
   The chord of a piece of parameter length h is within h^2/8 * max|B''| of
   the curve, and |B''| <= d (d - 1) M with M the largest second difference
   of the control points (Wang), so n = ceil(sqrt(d (d - 1) M / (8 flat_tol)))
   keeps every chord within ``flat_tol`` pixels (conics get a 4x margin).
   Chords lie inside convex arcs, so a ring loses at most about
   (2/3) flat_tol of area per pixel of outline: with FLAT_TOL = 1e-4 that is
   below 0.02/255 of coverage, far under what is measured.
2. Fill rule.  The rings are noded (shapely.union_all of their lines) and
   polygonized into faces with disjoint interiors; the winding number of each
   face is counted at a point inside it (ray crossings).  A face is filled
   when it passes the rule (nonzero: != 0, evenodd: odd).  This is exact for
   self-intersecting and overlapping contours alike.
3. Coverage.  Each face (or region) is cut into one-pixel row strips and each
   strip into its pixel squares (vectorised shapely.intersection over arrays
   of boxes); coverage = the area inside the pixel (a pixel has area 1).
4. The ideal accumulator.  From the same faces, sum(winding x area) per pixel
   with the fill rule applied to that sum is what a perfect area-accumulating
   rasterizer (bezraster's model) computes.  Where it differs from the truth
   (``Truth.limited``) the error belongs to the model, not to an
   implementation.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import shapely

#: Chord tolerance of the oracle's own flattening, in pixels.
FLAT_TOL = 1e-4

#: Verb codes of the bezraster.path format (restated: this module does not
#: import bezraster's geometry).
MOVE, LINE, QUAD, CUBIC, CLOSE = 0, 1, 2, 3, 255

#: A pixel is an edge pixel when its exact coverage is strictly inside (0, 1).
EDGE_EPS = 1e-9

#: Pixels where the ideal accumulator is off by more than this are "limited".
MODEL_EPS = 0.5 / 255

#: Most pieces one segment is cut into (a bound on the work for huge curves).
MAX_PIECES = 200_000


# ------------------------------------------------------------------ rings

def bezier_points(ctrl: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Points of the Bezier with control points ``ctrl`` (k, 2) at ``t`` (Bernstein sum)."""
    d = len(ctrl) - 1
    t = t[:, None]
    return sum(math.comb(d, i) * t**i * (1.0 - t) ** (d - i) * ctrl[i] for i in range(d + 1))


def conic_points(ctrl: np.ndarray, weight: float, t: np.ndarray) -> np.ndarray:
    """Points of the rational quadratic (Skia's conic) with this middle weight at ``t``."""
    t = t[:, None]
    b0, b1, b2 = (1 - t) ** 2, 2 * weight * t * (1 - t), t**2
    return (b0 * ctrl[0] + b1 * ctrl[1] + b2 * ctrl[2]) / (b0 + b1 + b2)


def pieces_for(ctrl: np.ndarray, flat_tol: float = FLAT_TOL, weight: float = 1.0) -> int:
    """Uniform pieces that keep every chord within ``flat_tol`` of the curve."""
    d = len(ctrl) - 1
    if d < 2:
        return 1
    second = np.hypot(*(ctrl[2:] - 2.0 * ctrl[1:-1] + ctrl[:-2]).T).max()
    bound = d * (d - 1) * second * (4.0 if weight != 1.0 else 1.0)
    return max(1, min(MAX_PIECES, math.ceil(math.sqrt(bound / (8.0 * flat_tol)))))


class _Rings:
    """Collects closed rings (first vertex not repeated, at least 3 vertices)."""

    def __init__(self):
        self.rings: list[np.ndarray] = []
        self.current: list[np.ndarray] = []

    def move(self, point) -> None:
        self.finish()
        self.current.append(np.asarray(point, dtype=np.float64).reshape(1, 2))

    def last(self) -> np.ndarray:
        return self.current[-1][-1:]

    def extend(self, points: np.ndarray) -> None:
        self.current.append(points)

    def finish(self) -> list[np.ndarray]:
        if self.current:
            ring = np.vstack(self.current)
            if len(ring) > 1 and np.array_equal(ring[0], ring[-1]):
                ring = ring[:-1]
            if len(ring) >= 3:
                self.rings.append(ring)
        self.current = []
        return self.rings


def path_rings(verbs, points, flat_tol: float = FLAT_TOL) -> list[np.ndarray]:
    """Closed rings (n, 2) of a path in bezraster.path arrays; every contour closed."""
    verbs = np.asarray(verbs)
    points = np.asarray(points, dtype=np.float64)
    out, p = _Rings(), 0
    for verb in verbs:
        verb = int(verb)
        if verb == MOVE:
            out.move(points[p])
            p += 1
        elif verb == CLOSE:
            out.finish()
        else:
            ctrl = np.vstack([out.last(), points[p:p + verb]])
            p += verb
            n = pieces_for(ctrl, flat_tol)
            out.extend(bezier_points(ctrl, np.arange(1, n + 1) / n))
    return out.finish()


def skia_path_rings(path, flat_tol: float = FLAT_TOL) -> list[np.ndarray]:
    """Closed rings of a skia.Path (conics included), every contour closed as a fill does."""
    import skia
    out = _Rings()
    it = skia.Path.Iter(path, True)  # forceClose: fills close every contour
    while True:
        verb, pts = it.next()
        if verb == skia.Path.kDone_Verb:
            return out.finish()
        ctrl = np.array([(q.x(), q.y()) for q in pts], dtype=np.float64)
        if verb == skia.Path.kMove_Verb:
            out.move(ctrl[0])
        elif verb == skia.Path.kClose_Verb:
            out.finish()
        elif verb == skia.Path.kConic_Verb:
            w = it.conicWeight()
            n = pieces_for(ctrl, flat_tol, w)
            out.extend(conic_points(ctrl, w, np.arange(1, n + 1) / n))
        else:
            n = pieces_for(ctrl, flat_tol)
            out.extend(bezier_points(ctrl, np.arange(1, n + 1) / n))


# ------------------------------------------------------------- fill rule

def winding_numbers(rings: list[np.ndarray], probes: np.ndarray) -> np.ndarray:
    """Winding number of the rings around each probe point (crossing count)."""
    total = np.zeros(len(probes), dtype=np.int64)
    px, py = probes[:, 0][:, None], probes[:, 1][:, None]
    for ring in rings:
        a, b = ring, np.roll(ring, -1, axis=0)
        for lo in range(0, len(a), 2048):
            ax, ay = a[lo:lo + 2048, 0], a[lo:lo + 2048, 1]
            bx, by = b[lo:lo + 2048, 0], b[lo:lo + 2048, 1]
            cross = (bx - ax) * (py - ay) - (by - ay) * (px - ax)
            up = (ay <= py) & (by > py) & (cross > 0)
            down = (ay > py) & (by <= py) & (cross < 0)
            total += up.sum(axis=1) - down.sum(axis=1)
    return total


def faces_and_windings(rings: list[np.ndarray], clip: shapely.Geometry | None = None
                       ) -> tuple[list[shapely.Polygon], np.ndarray]:
    """The faces of the noded outline (disjoint interiors) and the winding number in each.

    With ``clip`` (a polygon), the outline is cut a little outside it first
    and the faces are those that meet it: far-off geometry costs nothing.
    """
    if not rings:
        return [], np.zeros(0, dtype=np.int64)
    lines = shapely.MultiLineString([np.vstack([r, r[:1]]) for r in rings])
    if clip is None:
        noded = shapely.union_all(shapely.get_parts(lines))
    else:
        lines = shapely.intersection(lines, clip.buffer(2.0, join_style="mitre"))
        noded = shapely.union_all([lines, clip.boundary])
    faces = [f for f in shapely.get_parts(shapely.polygonize(shapely.get_parts(noded)))
             if f.area > 0 and (clip is None or f.intersects(clip))]
    if not faces:
        return [], np.zeros(0, dtype=np.int64)
    probes = np.array([f.point_on_surface().coords[0] for f in faces])
    return faces, winding_numbers(rings, probes)


def fill_rule_keeps(w: np.ndarray, evenodd: bool) -> np.ndarray:
    return (w % 2 == 1) if evenodd else (w != 0)


def winding_regions(rings: list[np.ndarray], clip: shapely.Geometry) -> dict:
    """{winding number: region of the plane (within ``clip``) with that winding}, 0 left out."""
    faces, w = faces_and_windings(rings, clip)
    regions = {}
    for k in sorted(set(w.tolist()) - {0}):
        region = shapely.union_all([f for f, wi in zip(faces, w) if wi == k])
        regions[k] = shapely.intersection(region, clip)
    return regions


def filled_region(rings: list[np.ndarray], width: int, height: int,
                  fill_rule: str = "nonzero") -> shapely.Geometry:
    """The region (within the canvas) that the rings fill under the rule."""
    check_fill_rule(fill_rule)
    faces, w = faces_and_windings(rings, shapely.box(0, 0, width, height))
    kept = [f for f, k in zip(faces, fill_rule_keeps(w, fill_rule == "evenodd")) if k]
    region = shapely.union_all(kept) if kept else shapely.Polygon()
    return shapely.intersection(region, shapely.box(0, 0, width, height))


def check_fill_rule(fill_rule: str) -> None:
    if fill_rule not in ("nonzero", "evenodd"):
        raise ValueError(f"fill_rule must be 'nonzero' or 'evenodd', got {fill_rule!r}")


# --------------------------------------------------------------- coverage

def polygon_areas(poly: shapely.Geometry, width: int, height: int):
    """Area of ``poly`` inside each pixel square it meets: (rows, cols, areas)."""
    out = ([], [], [])
    if poly.is_empty:
        return np.zeros(0, int), np.zeros(0, int), np.zeros(0)
    x0, y0, x1, y1 = poly.bounds
    rows = np.arange(max(0, math.floor(y0)), min(height, math.ceil(y1)))
    c0, c1 = max(0, math.floor(x0)), min(width, math.ceil(x1))
    if rows.size and c0 < c1:
        strips = shapely.intersection(poly, shapely.box(c0, rows, c1, rows + 1))
        for row, strip in zip(rows, strips):
            if strip.is_empty:
                continue
            sx0, _, sx1, _ = strip.bounds
            cols = np.arange(max(c0, math.floor(sx0)), min(c1, math.ceil(sx1)))
            out[0].append(np.full(cols.size, row))
            out[1].append(cols)
            out[2].append(shapely.area(shapely.intersection(
                strip, shapely.box(cols, row, cols + 1, row + 1))))
    if not out[0]:
        return np.zeros(0, int), np.zeros(0, int), np.zeros(0)
    return tuple(np.concatenate(part) for part in out)


def region_coverage(region: shapely.Geometry, width: int, height: int) -> np.ndarray:
    """Area of the region inside each pixel square, (height, width) floats in 0..1."""
    cov = np.zeros((height, width))
    rows, cols, areas = polygon_areas(region, width, height)
    np.add.at(cov, (rows, cols), areas)
    return np.clip(cov, 0.0, 1.0)


def accumulate(integral: np.ndarray, evenodd: bool) -> np.ndarray:
    """The fill rule applied to a pixel's integral of the winding number (the model)."""
    if evenodd:
        folded = np.abs(integral) % 2.0
        return np.where(folded > 1.0, 2.0 - folded, folded)
    return np.minimum(np.abs(integral), 1.0)


@dataclass
class Truth:
    """What the oracle knows about an outline on a canvas.

    exact: the true coverage (area of the filled region in each pixel).
    accumulated: what an *ideal* area-accumulating rasterizer gives (the
        model of bezraster, FreeType and font-rs): the fill rule applied to
        the pixel's integral of the winding number, instead of point by point.
        The two differ only in pixels that hold regions of different winding
        whose rule does not commute with averaging, e.g. a +1 and a -1 region
        (both filled under nonzero, summing to 0), or a 1 and a 2 region under
        evenodd: near self-intersections and overlapping contours.
    limited: pixels where they differ by more than MODEL_EPS; errors there are
        a property of the model, not of an implementation.
    """
    exact: np.ndarray
    accumulated: np.ndarray
    limited: np.ndarray


def rings_truth(rings: list[np.ndarray], width: int, height: int,
                fill_rule: str = "nonzero") -> Truth:
    """The Truth of closed rings (device pixels, y down) on a width x height canvas."""
    check_fill_rule(fill_rule)
    evenodd = fill_rule == "evenodd"
    faces, w = faces_and_windings(rings, shapely.box(0, 0, width, height))
    exact = np.zeros((height, width))
    integral = np.zeros_like(exact)
    for face, wi, keep in zip(faces, w, fill_rule_keeps(w, evenodd)):
        if wi == 0:
            continue
        rows, cols, areas = polygon_areas(face, width, height)
        np.add.at(integral, (rows, cols), wi * areas)
        if keep:
            np.add.at(exact, (rows, cols), areas)
    exact = np.clip(exact, 0.0, 1.0)
    accumulated = accumulate(integral, evenodd)
    return Truth(exact, accumulated, np.abs(accumulated - exact) > MODEL_EPS)


@dataclass
class Case:
    """One oracle input: a path (raw arrays) on a canvas, with a fill rule."""
    name: str
    verbs: np.ndarray
    points: np.ndarray
    width: int
    height: int
    fill_rule: str = "nonzero"


def truth(case: Case, flat_tol: float = FLAT_TOL) -> Truth:
    check_fill_rule(case.fill_rule)
    return rings_truth(path_rings(case.verbs, case.points, flat_tol),
                       case.width, case.height, case.fill_rule)


def exact_coverage(verbs, points, width: int, height: int, fill_rule: str = "nonzero",
                   flat_tol: float = FLAT_TOL) -> np.ndarray:
    """(height, width) float coverage in [0, 1]: the exact area in each pixel."""
    return truth(Case("", np.asarray(verbs), np.asarray(points), width, height, fill_rule),
                 flat_tol).exact


def error_stats(approx: np.ndarray, exact: np.ndarray, exclude: np.ndarray | None = None) -> dict:
    """Errors of ``approx`` against ``exact``, in units of 1/255.

    mean: mean |error| over edge pixels (0 < exact < 1); max: over all
    pixels; bias: mean signed error over edge pixels (negative: area lost);
    edge_pixels: their count.  Pixels where ``exclude`` is True (the model-
    limited pixels of Truth) are left out of all of them.
    """
    keep = np.ones(exact.shape, dtype=bool) if exclude is None else ~exclude
    edge = (exact > EDGE_EPS) & (exact < 1.0 - EDGE_EPS) & keep
    err = (approx - exact) * 255.0
    return {"mean": float(np.abs(err[edge]).mean()) if edge.any() else 0.0,
            "max": float(np.abs(err[keep]).max()) if keep.any() else 0.0,
            "bias": float(err[edge].mean()) if edge.any() else 0.0,
            "edge_pixels": int(edge.sum())}
