"""The stroke of a path by the SVG definition, built in shapely without Skia's stroker.

Used by goldens/stroke_oracle.py (the reference is Skia's outline united with
this region) and goldens/stroke_check.py (which compares the two).

Construction, in user space, with pen half-width r:
- per line segment a rectangle;
- per curve the region swept by its normal segment [p - r n, p + r n]: the
  union of the quadrilaterals between normals sampled densely enough that the
  sampled centre line and both offsets sag less than OFFSET_TOL device px
  (`refine` adds samples where the tangent turns fast, as at a near-cusp),
  each quadrilateral made valid by GEOS (a bow tie where the inner offset
  folds over, under a thick pen on a tight curve, becomes its two triangles);
- at each vertex between segments, and at the start of a closed subpath, the
  join on the outer side: the miter quadrilateral unless the miter length /
  width ratio 1 / sin(angle / 2) exceeds the limit, else the bevel triangle;
  round: a circular sector; a 180-degree turn: a half disk (round) or nothing;
- at the ends of an open subpath the caps: none (butt), a half-width
  rectangle (square), a half disk (round);
- a subpath whose segments all have zero length (or a moveTo closed at once):
  a disk (round cap), an axis-aligned square (square cap), nothing (butt).
Zero-length segments inside a subpath are dropped; a segment's end direction
is towards its first (from its last) distinct control point.

Exact cusps (the tangent reverses) get no join: the normal flips without
sweeping anything, which is what the SVG definition says and where Skia adds
a circle.
"""

from __future__ import annotations

import math

import numpy as np
import shapely
import skia

ARC_STEPS = 4096          # points per full circle for round joins, caps and dots
OFFSET_TOL = 2e-4         # device px: sag of the sampled centre line and offset lines


# --- segments of a path ---------------------------------------------------------------------

def subpaths(path: skia.Path) -> list[tuple[list, bool, tuple]]:
    """[(segments, closed, start point)] of a skia.Path; a segment is (ctrl (k, 2), weight)."""
    out, segs, start, closed = [], [], None, False
    it = skia.Path.Iter(path, False)
    while True:
        verb, points = it.next()
        if verb in (skia.Path.kMove_Verb, skia.Path.kDone_Verb):
            if start is not None:
                out.append((segs, closed, start))
            if verb == skia.Path.kDone_Verb:
                return out
            segs, start, closed = [], (points[0].x(), points[0].y()), False
            continue
        if verb == skia.Path.kClose_Verb:
            closed = True
            continue
        ctrl = np.array([(p.x(), p.y()) for p in points], dtype=np.float64)
        segs.append((ctrl, it.conicWeight() if verb == skia.Path.kConic_Verb else 1.0))


def evaluate(ctrl: np.ndarray, weight: float, t: np.ndarray):
    """Points and derivatives of a Bezier (weight 1) or conic segment at t."""
    d = len(ctrl) - 1
    tt = t[:, None]
    if weight == 1.0:
        p = sum(math.comb(d, i) * tt**i * (1 - tt) ** (d - i) * ctrl[i] for i in range(d + 1))
        diff = d * (ctrl[1:] - ctrl[:-1])
        dp = sum(math.comb(d - 1, i) * tt**i * (1 - tt) ** (d - 1 - i) * diff[i] for i in range(d))
        return p, dp
    b = np.hstack([(1 - tt) ** 2, 2 * weight * tt * (1 - tt), tt**2])
    db = np.hstack([-2 * (1 - tt), 2 * weight * (1 - 2 * tt), 2 * tt])
    num, den = b @ ctrl, b.sum(axis=1, keepdims=True)
    dnum, dden = db @ ctrl, db.sum(axis=1, keepdims=True)
    return num / den, (dnum * den - num * dden) / den**2


def is_degenerate(ctrl: np.ndarray) -> bool:
    return bool(np.all(ctrl == ctrl[0]))


def end_tangents(ctrl: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unit directions at the start and end: towards the first / from the last distinct point."""
    first = next(p for p in ctrl[1:] if not np.array_equal(p, ctrl[0]))
    last = next(p for p in ctrl[-2::-1] if not np.array_equal(p, ctrl[-1]))
    u, v = first - ctrl[0], ctrl[-1] - last
    return u / np.hypot(*u), v / np.hypot(*v)


# --- pieces of the SVG stroke ----------------------------------------------------------------

def left(d: np.ndarray) -> np.ndarray:
    return np.array([-d[1], d[0]])


def sector(center, r: float, a0: float, a1: float) -> shapely.Polygon:
    """Circular sector from angle a0 to a1 (radians, a1 > a0), centre included."""
    n = max(2, math.ceil(ARC_STEPS * (a1 - a0) / (2 * math.pi)))
    a = np.linspace(a0, a1, n + 1)
    arc = np.column_stack([center[0] + r * np.cos(a), center[1] + r * np.sin(a)])
    return shapely.Polygon(np.vstack([center, arc]))


def chord_pieces(ctrl: np.ndarray) -> int:
    """Uniform pieces keeping the chords of a Bezier within OFFSET_TOL of it (Wang:
    the error of a piece of parameter length h is <= h^2 / 8 max|B''|), for
    device-space control points. (Conics go through the same bound on their
    control polygon, times 4 for the weight.) This module imports nothing of
    the repository, so that tests can load it beside their own oracle.py."""
    if len(ctrl) < 3:
        return 1
    d = len(ctrl) - 1
    second = np.abs(ctrl[2:] - 2 * ctrl[1:-1] + ctrl[:-2]).max()
    return max(1, math.ceil(math.sqrt(4 * d * (d - 1) * second / (8 * OFFSET_TOL))))


def refine(ctrl: np.ndarray, weight: float, t: np.ndarray, max_turn: float,
           rounds: int = 40) -> np.ndarray:
    """Insert parameters until the tangent turns by at most max_turn between samples.

    Uniform samples step over a near-cusp, where the tangent swings by almost
    180 degrees within a tiny parameter range (the normal sweeps a half disk
    there). At an exact cusp the tangent jumps; the rounds stop it after 2^-40.
    """
    for _ in range(rounds):
        _, dp = evaluate(ctrl, weight, t)
        ang = np.arctan2(dp[:, 1], dp[:, 0])
        turn = np.abs((np.diff(ang) + math.pi) % (2 * math.pi) - math.pi)
        split = np.nonzero(turn > max_turn)[0]
        if split.size == 0 or t.size > 400000:
            break
        t = np.sort(np.concatenate([t, (t[split] + t[split + 1]) / 2]))
    return t


def segment_sweep(ctrl: np.ndarray, weight: float, r: float, scale: float):
    """The region swept by the normal segment of half-length r along one segment."""
    if len(ctrl) == 2:
        d = ctrl[1] - ctrl[0]
        n = left(d / np.hypot(*d)) * r
        return shapely.Polygon([ctrl[0] + n, ctrl[1] + n, ctrl[1] - n, ctrl[0] - n])
    p, dp = evaluate(ctrl, weight, np.linspace(0, 1, 257))
    speed = np.hypot(dp[:, 0], dp[:, 1])
    turning = np.abs(np.diff(np.unwrap(np.arctan2(dp[:, 1], dp[:, 0])))).sum()
    length = np.hypot(*np.diff(p, axis=0).T).sum()
    # Pieces for a chord sag below OFFSET_TOL on the centre line and on the offsets
    # (sag ~ radius x angle^2 / 8 per piece), plus a floor for curvature peaks.
    by_angle = turning * math.sqrt(r * scale / (8 * OFFSET_TOL))
    n = int(min(60000, max(64, 4 * chord_pieces(ctrl * scale), by_angle, length * scale)))
    t = refine(ctrl, weight, np.linspace(0, 1, n + 1), max_turn=math.sqrt(8 * OFFSET_TOL / (r * scale)))
    p, dp = evaluate(ctrl, weight, t)
    speed = np.hypot(dp[:, 0], dp[:, 1])
    ok = speed > 1e-12 * max(1.0, np.abs(ctrl).max())
    p, dp, speed = p[ok], dp[ok], speed[ok]  # drop a cusp's own sample: its normal is undefined
    nrm = np.column_stack([-dp[:, 1], dp[:, 0]]) / speed[:, None] * r
    a, b = p + nrm, p - nrm
    quads = np.stack([a[:-1], a[1:], b[1:], b[:-1]], axis=1)
    polys = shapely.make_valid(shapely.polygons(quads))
    return shapely.union_all(polys)


def join(v, d1, d2, r: float, kind: str, limit: float):
    """The join at vertex v from incoming unit direction d1 to outgoing d2 (outer side)."""
    cross, dot = d1[0] * d2[1] - d1[1] * d2[0], float(np.dot(d1, d2))
    if abs(cross) < 1e-12:
        if dot > 0:
            return None
        if kind != "round":  # a 180-degree turn: the bevel has no area, the miter is unbounded
            return None
        a = math.atan2(d1[1], d1[0])
        return sector(v, r, a - math.pi / 2, a + math.pi / 2)
    side = -1.0 if cross > 0 else 1.0    # the outer side is away from the turn
    o1, o2 = side * left(d1), side * left(d2)
    if kind == "round":
        a0 = math.atan2(o1[1], o1[0])
        turn = math.atan2(o1[0] * o2[1] - o1[1] * o2[0], float(np.dot(o1, o2)))
        return sector(v, r, min(a0, a0 + turn), max(a0, a0 + turn))
    bevel = shapely.Polygon([v, v + r * o1, v + r * o2])
    if kind == "bevel" or 1.0 / math.sqrt((1 + dot) / 2) > limit:
        return bevel
    return shapely.Polygon([v, v + r * o1, v + r * (o1 + o2) / (1 + dot), v + r * o2])


def cap(p, u, r: float, kind: str):
    """The cap at end point p whose outward direction is u."""
    n = left(u) * r
    if kind == "square":
        return shapely.Polygon([p + n, p + n + r * u, p - n + r * u, p - n])
    if kind == "round":
        a = math.atan2(u[1], u[0])
        return sector(p, r, a - math.pi / 2, a + math.pi / 2)
    return None


def dot_region(p, r: float, kind: str):
    """A zero-length subpath: a disk, an axis-aligned square, or nothing (butt)."""
    if kind == "round":
        return sector(p, r, 0, 2 * math.pi)
    if kind == "square":
        return shapely.box(p[0] - r, p[1] - r, p[0] + r, p[1] + r)
    return None


def svg_stroke_region(path: skia.Path, r: float, join_kind: str, cap_kind: str, limit: float,
                      scale: float):
    """The stroke of `path` with pen half-width r, by the SVG definition (no dashes)."""
    parts = []
    for segs, closed, start in subpaths(path):
        live = [(c, w) for c, w in segs if not is_degenerate(c)]
        if not live:
            if segs or closed:
                parts.append(dot_region(np.array(start), r, cap_kind))
            continue
        tangents = [end_tangents(c) for c, _ in live]
        for c, w in live:
            parts.append(segment_sweep(c, w, r, scale))
        for i in range(1, len(live)):
            parts.append(join(live[i][0][0], tangents[i - 1][1], tangents[i][0], r, join_kind, limit))
        first, last = live[0][0][0], live[-1][0][-1]
        if closed:
            if not np.allclose(first, last, rtol=0, atol=1e-9):  # the closing line
                d = first - last
                d = d / np.hypot(*d)
                parts.append(segment_sweep(np.array([last, first]), 1.0, r, scale))
                parts.append(join(last, tangents[-1][1], d, r, join_kind, limit))
                parts.append(join(first, d, tangents[0][0], r, join_kind, limit))
            else:
                parts.append(join(first, tangents[-1][1], tangents[0][0], r, join_kind, limit))
        else:
            parts.append(cap(first, -tangents[0][0], r, cap_kind))
            parts.append(cap(last, tangents[-1][1], r, cap_kind))
    parts = [p for p in parts if p is not None and not p.is_empty]
    return shapely.union_all(parts) if parts else shapely.Polygon()
