"""Independent stroke regions for the stroke property tests, and their exact coverage.

Nothing here uses bezraster's geometry: the reference regions are built in
shapely (GEOS) from the centre line, and the coverage of a region is the area
of its intersection with each pixel square (tests/oracle.polygon_areas).

- Polylines (straight segments): ``shapely.LineString.buffer``, whose model is
  SVG's for lines: one rectangle per segment, the join on the outer side of
  each vertex, the caps at the ends (butt = "flat", square, round: a half
  disk). Where GEOS and SVG differ the region is patched:
  * a miter beyond the limit: GEOS squares the miter off at limit x r, SVG
    bevels it, so miters are the bevel buffer plus the miter triangle
    (offset corner, tip, offset corner) of each corner within the limit
    (SVG's test: 1 / sin(alpha / 2) <= limit, alpha the angle between the
    segments; GEOS's mitre ratio is the same quantity, tip distance / r);
  * round joins and caps: GEOS draws arcs with ``quad_segs`` chords per
    quarter circle; 512 puts them within r * 5e-6 of the circle;
  * a closed polyline: GEOS caps a closed LineString at its first point
    instead of joining there, so the ring is buffered with its first
    segment repeated at the end (the join at the closing vertex is then an
    ordinary one, and the repeated segment adds nothing to the union);
  * a line running back over itself several times loses its caps in GEOS,
    and GEOS rounds a bevel or miter where the line turns back by 180
    degrees, so round joins come from buffers of two segments at a time
    and the other joins are closed-form triangles on the segments'
    rectangles (open_polyline_region);
  * dashes: cut by arc length along the polyline (shapely.ops.substring), SVG's
    rule that each subpath restarts the pattern at the offset, and on a closed
    polyline that starts and ends "on" the last dash runs on into the first.
- Curves: goldens/svg_stroke.py, the SVG definition (the region swept by the
  normal segment, sampled to 2e-4 px, plus joins and caps), which uses no
  stroker; dashed curves are first cut by Skia's dash path effect at high
  resolution (arc length only, no stroking) into sub-curves.
- Hairlines (device width <= 1): Skia's hairline model, which bezraster
  follows: per straight piece a parallelogram of unit height along its minor
  axis, open ends lengthened by the cap (round pi/8 px, square 1/2), united,
  times the width (alpha scale).
"""

from __future__ import annotations

import math

import numpy as np
import shapely
import shapely.ops

from oracle import polygon_areas

from goldens import svg_stroke  # the SVG definition of a stroke; imports no bezraster

QUAD_SEGS = 512
CAP_STYLE = {"butt": "flat", "square": "square", "round": "round"}
HAIRLINE_CAP_EXTENSION = {"butt": 0.0, "square": 0.5, "round": math.pi / 8}
SKIA_RES_SCALE = 1024.0


# --- exact coverage ---------------------------------------------------------------------

def coverage(region, width: int, height: int) -> np.ndarray:
    """(height, width): area of ``region`` in each pixel square."""
    cov = np.zeros((height, width))
    if region is None or region.is_empty:
        return cov
    rows, cols, areas = polygon_areas(region, width, height)
    np.add.at(cov, (rows, cols), areas)
    return np.clip(cov, 0.0, 1.0)


def error_stats(alpha: np.ndarray, exact: np.ndarray) -> dict:
    """In 1/255: mean |error| over the pixels the outline passes through (exact
    coverage strictly inside (0, 1)), max |error| over all pixels."""
    edge = (exact > 1e-9) & (exact < 1 - 1e-9)
    err = (alpha - exact) * 255.0
    return {"mean": float(np.abs(err[edge]).mean()) if edge.any() else 0.0,
            "max": float(np.abs(err).max()), "edge_pixels": int(edge.sum())}


# --- polylines: shapely buffers ------------------------------------------------------------

def _unit(v):
    return v / math.hypot(v[0], v[1])


def miter_tip(v, d1, d2, r: float, limit: float):
    """The triangle a miter adds to a bevel at vertex v (incoming unit d1,
    outgoing d2), or None past the limit or for a straight or reversed turn."""
    cross = d1[0] * d2[1] - d1[1] * d2[0]
    dot = float(np.dot(d1, d2))
    if abs(cross) < 1e-12 or 1.0 / math.sqrt((1.0 + dot) / 2.0) > limit:
        return None
    side = -1.0 if cross > 0 else 1.0          # the outer side is away from the turn
    o1 = side * np.array([-d1[1], d1[0]])
    o2 = side * np.array([-d2[1], d2[0]])
    tip = v + r * (o1 + o2) / (1.0 + dot)
    return shapely.Polygon([v + r * o1, tip, v + r * o2])


def _distinct(points) -> np.ndarray:
    pts = np.asarray(points, dtype=float)
    keep = np.concatenate([[True], np.hypot(*np.diff(pts, axis=0).T) > 0])
    return pts[keep]


def _buffer(points, r: float, cap: str, style: str = "round"):
    return shapely.LineString(points).buffer(r, quad_segs=QUAD_SEGS, cap_style=CAP_STYLE[cap],
                                             join_style=style)


def bevel_triangle(v, d1, d2, r: float):
    """The bevel at vertex v between unit directions d1 and d2 (outer side),
    or None for a straight or reversed turn (a 180-degree bevel has no area)."""
    cross = d1[0] * d2[1] - d1[1] * d2[0]
    if abs(cross) < 1e-12:
        return None
    side = -1.0 if cross > 0 else 1.0
    o1 = side * np.array([-d1[1], d1[0]])
    o2 = side * np.array([-d2[1], d2[0]])
    return shapely.Polygon([v, v + r * o1, v + r * o2])


def round_sector(v, d1, d2, r: float):
    """The round join at vertex v between unit directions d1 and d2: the
    circular sector on the outer side, from the offset point of d1 through
    the outer bisector (d1 - d2) to that of d2 (a half disk ahead of v where
    the line turns straight back), or None for a straight turn."""
    turn = math.atan2(abs(d1[0] * d2[1] - d1[1] * d2[0]), float(np.dot(d1, d2)))
    if turn < 1e-12:
        return None
    mid = _unit(np.asarray(d1) - np.asarray(d2))
    a_mid = math.atan2(mid[1], mid[0])
    angles = a_mid + np.linspace(-turn / 2, turn / 2, 4 * QUAD_SEGS + 1)
    arc = v + r * np.column_stack([np.cos(angles), np.sin(angles)])
    return shapely.Polygon(np.vstack([v, arc])).buffer(0)


def open_polyline_region(points, r: float, join: str, cap: str, limit: float,
                         closed: bool = False):
    """SVG stroke of an open polyline (closed: every vertex joined, no caps).

    Built in closed form on segment rectangles (two-point butt buffers),
    not as one GEOS buffer: GEOS drops the caps of a line that runs back
    over itself several times (measured on (8,8) (8,10) (8,8) (8,10) (8,8),
    whose round capped buffer has the area of its rectangle alone); GEOS
    puts a round fillet where a bevelled or mitred line turns back by 180
    degrees (SVG: nothing); and GEOS's buffer of a segment shorter than the
    pen next to a sharp turn loses part of that segment's own rectangle
    (measured: (8.106, 8.211) (8, 8) (8.764, 8) at r = 1, whose round
    buffer covers 136/255 of pixel (8, 8) where the two rectangles alone
    cover 195/255).  Joins are the outer side's sector (round_sector),
    bevel triangle, or bevel plus miter triangle; caps are svg_stroke's
    half-width rectangle or half disk (a capped two-point buffer would cap
    both ends)."""
    pts = _distinct(points)
    if len(pts) == 1:
        p = pts[0]
        if cap == "round":
            return shapely.Point(p).buffer(r, quad_segs=QUAD_SEGS)
        if cap == "square":
            return shapely.box(p[0] - r, p[1] - r, p[0] + r, p[1] + r)
        return shapely.Polygon()
    inner = range(1, len(pts) - 1)
    parts = [_buffer(pts[i:i + 2], r, "butt") for i in range(len(pts) - 1)]
    turns = [(pts[i], _unit(pts[i] - pts[i - 1]), _unit(pts[i + 1] - pts[i])) for i in inner]
    if join == "round":
        parts += [round_sector(v, d1, d2, r) for v, d1, d2 in turns]
    else:
        parts += [bevel_triangle(v, d1, d2, r) for v, d1, d2 in turns]
        if join == "miter":
            parts += [miter_tip(v, d1, d2, r, limit) for v, d1, d2 in turns]
    if not closed:  # caps: a half-width rectangle or a half disk beyond each end
        parts += [svg_stroke.cap(pts[0], _unit(pts[0] - pts[1]), r, cap),
                  svg_stroke.cap(pts[-1], _unit(pts[-1] - pts[-2]), r, cap)]
    return shapely.union_all([p for p in parts if p is not None])


def closed_polyline_region(points, r: float, join: str, limit: float):
    """SVG stroke of a closed polyline: every vertex is a join."""
    pts = _distinct(points)
    if np.array_equal(pts[0], pts[-1]):
        pts = pts[:-1]
    if len(pts) == 1:
        return shapely.Polygon()
    return open_polyline_region(np.vstack([pts, pts[:2]]), r, join, "butt", limit, closed=True)


def dash_intervals(length: float, pattern, offset: float) -> list[tuple[float, float]]:
    """(start, end) arc lengths of the dashes along a contour of this length."""
    pattern = list(pattern) * (2 if len(pattern) % 2 else 1)
    period = sum(pattern)
    s = -(offset % period)
    out, i = [], 0
    while s < length:
        a, b = s, s + pattern[i]
        if i % 2 == 0 and b > 0:
            out.append((max(a, 0.0), min(b, length)))
        s, i = b, (i + 1) % len(pattern)
    return out


def dashed_polylines(points, closed: bool, pattern, offset: float) -> list[np.ndarray]:
    """The dashes of a polyline as open polylines (module notes)."""
    pts = _distinct(points)
    if closed and not np.array_equal(pts[0], pts[-1]):
        pts = np.vstack([pts, pts[:1]])
    line = shapely.LineString(pts)
    spans = dash_intervals(line.length, pattern, offset)
    if closed and len(spans) > 1 and spans[0][0] == 0.0 and spans[-1][1] >= line.length:
        last = shapely.ops.substring(line, spans[-1][0], line.length)
        first = shapely.ops.substring(line, 0.0, spans[0][1])
        merged = np.vstack([np.asarray(last.coords), np.asarray(first.coords)[1:]])
        return [merged] + [np.asarray(shapely.ops.substring(line, a, b).coords)
                           for a, b in spans[1:-1]]
    return [np.asarray(shapely.ops.substring(line, a, b).coords) for a, b in spans]


def polyline_region(points, closed: bool, width: float, join: str = "miter",
                    cap: str = "butt", limit: float = 4.0, dash=None, offset: float = 0.0):
    """The SVG stroke region of a polyline, from shapely buffers."""
    r = width / 2.0
    if dash:
        parts = [open_polyline_region(p, r, join, cap, limit)
                 for p in dashed_polylines(points, closed, dash, offset)]
        return shapely.union_all(parts) if parts else shapely.Polygon()
    if closed:
        return closed_polyline_region(points, r, join, limit)
    return open_polyline_region(points, r, join, cap, limit)


# --- curves: the SVG definition ----------------------------------------------------------

def skia_path(verbs, points):
    from bezraster.interop.skia import skia_path as build  # a verb-by-verb copy into skia.Path
    return build(verbs, points)


def skia_dashed(path, pattern, offset: float):
    """The dashes of a skia.Path as sub-curves (Skia's dash path effect, no stroking)."""
    import skia
    pattern = list(pattern) * (2 if len(pattern) % 2 else 1)
    paint = skia.Paint(Style=skia.Paint.kStroke_Style, StrokeWidth=0.0)
    paint.setPathEffect(skia.DashPathEffect.Make([float(v) for v in pattern], float(offset)))
    out = skia.Path()
    paint.getFillPath(path, out, None, SKIA_RES_SCALE)
    return out


def _speed_minima(ctrl: np.ndarray):
    """(t, point, derivative) at each local minimum of |B'(t)| inside (0, 1)."""
    t = np.linspace(0.0, 1.0, 2001)
    speed = np.hypot(*svg_stroke.evaluate(ctrl, 1.0, t)[1].T)
    out = []
    for i in np.nonzero((speed[1:-1] <= speed[:-2]) & (speed[1:-1] <= speed[2:]))[0] + 1:
        lo, hi = float(t[i - 1]), float(t[i + 1])
        for _ in range(60):                      # golden-section search of the minimum
            a, b = lo + (hi - lo) * 0.382, lo + (hi - lo) * 0.618
            sa, sb = (np.hypot(*svg_stroke.evaluate(ctrl, 1.0, np.array([x]))[1][0])
                      for x in (a, b))
            lo, hi = (lo, b) if sa < sb else (a, hi)
        tm = 0.5 * (lo + hi)
        if 1e-6 < tm < 1 - 1e-6:
            p, dp = svg_stroke.evaluate(ctrl, 1.0, np.array([tm]))
            out.append((tm, p[0], dp[0]))
    return out


def skia_turn_pieces(ctrl: np.ndarray, r: float) -> list:
    """What Skia adds to a curve's swept normals where its tangent reverses
    (the SVG definition sweeps nothing there), and bezraster follows:

    - a collinear curve is stroked as lines through its turning points with
      180-degree round joins: a half disk beyond each turning point;
    - at a cusp of any other cubic (its derivative vanishes; SkFindCubicCusp),
      a disk."""
    if len(ctrl) < 3 or svg_stroke.is_degenerate(ctrl):
        return []
    ref_dir = next(p for p in ctrl[1:] if not np.array_equal(p, ctrl[0])) - ctrl[0]
    u = ref_dir / np.hypot(*ref_dir)
    off = (ctrl - ctrl[0]) @ np.array([-u[1], u[0]])
    scale = float(np.abs(ctrl - ctrl[0]).max())
    pieces = []
    if np.all(np.abs(off) <= 1e-9 * max(1.0, scale)):   # collinear: lines and round joins
        for tm, p, _ in _speed_minima(ctrl):
            before = svg_stroke.evaluate(ctrl, 1.0, np.array([tm - 1e-4]))[1][0] @ u
            after = svg_stroke.evaluate(ctrl, 1.0, np.array([tm + 1e-4]))[1][0] @ u
            if before * after < 0:
                a = math.atan2(*(np.sign(before) * u)[::-1])
                pieces.append(svg_stroke.sector(p, r, a - math.pi / 2, a + math.pi / 2))
        return pieces
    legs = float(np.sum(np.diff(ctrl, axis=0) ** 2))     # Skia's precision: 1e-8 x this
    for _, p, dp in _speed_minima(ctrl):                # on |B'/3|^2
        if float(dp @ dp) / 9.0 <= 1e-8 * legs:
            pieces.append(shapely.Point(p).buffer(r, quad_segs=QUAD_SEGS))
    return pieces


def curve_region(verbs, points, width: float, join: str = "round", cap: str = "round",
                 limit: float = 4.0, dash=None, offset: float = 0.0):
    """The SVG stroke region of a path of lines and curves (goldens/svg_stroke.py),
    with Skia's additions where a curve's tangent reverses (skia_turn_pieces)."""
    path = skia_path(verbs, points)
    if dash:
        path = skia_dashed(path, dash, offset)
    region = svg_stroke.svg_stroke_region(path, width / 2.0, join, cap, limit, scale=1.0)
    extra = [piece for segs, _, _ in svg_stroke.subpaths(path) for ctrl, _ in segs
             for piece in skia_turn_pieces(ctrl, width / 2.0)]
    return shapely.union_all([region] + extra) if extra else region


# --- hairlines: Skia's model ---------------------------------------------------------------

def _parallelograms(a: np.ndarray, b: np.ndarray) -> list:
    d = b - a
    # At 45 degrees either axis is Skia's look; ties are decided as exact ones so that the
    # rounding of a finely sampled diagonal does not split it between the two (a cubic whose
    # controls sit on its start, sampled, made 104 segments with dx and dy a rounding apart).
    size = np.abs(d).sum(axis=1)
    x_major = np.abs(d[:, 0]) >= np.abs(d[:, 1]) - 1e-9 * size
    across = np.where(x_major[:, None], [0.0, 0.5], [0.5, 0.0])
    return list(shapely.polygons(np.stack([a - across, b - across, b + across, a + across],
                                          axis=1)))


def hairline_region(polylines, cap: str):
    """Union of the unit-height minor-axis parallelograms of [(points, closed)]."""
    extend = HAIRLINE_CAP_EXTENSION[cap]
    parts = []
    for points, closed in polylines:
        pts = _distinct(points)
        if len(pts) == 1:
            if extend > 0:
                x, y = pts[0]
                parts.append(shapely.box(x - extend, y - 0.5, x + extend, y + 0.5))
            continue
        if closed and not np.array_equal(pts[0], pts[-1]):
            pts = np.vstack([pts, pts[:1]])
        a, b = pts[:-1].copy(), pts[1:].copy()
        if not closed and extend > 0:
            a[0] = a[0] + extend * _unit(a[0] - b[0])
            b[-1] = b[-1] + extend * _unit(b[-1] - a[-1])
        parts.extend(_parallelograms(a, b))
    return shapely.union_all(parts) if parts else shapely.Polygon()


def hairline_alpha(width: float) -> float:
    """The alpha Skia (and bezraster) scales a hairline of this width by, opaque
    colour: round(255 * width) / 255 (width 0: a full-strength hairline)."""
    return 1.0 if width == 0 else int(width * 255 + 0.5) / 255.0


def sampled_polylines(verbs, points, tol: float = 1e-4) -> list[tuple[np.ndarray, bool]]:
    """[(fine polyline, closed)] of a path, chords within ``tol`` (Wang's bound)."""
    out, pts, closed, p = [], None, False, 0
    points = np.asarray(points, dtype=float)
    for verb in np.asarray(verbs).tolist():
        if verb == 0:
            if pts is not None:
                out.append((np.vstack(pts), closed))
            pts, closed = [points[p:p + 1]], False
            p += 1
        elif verb == 255:
            closed = True
        else:
            ctrl = np.vstack([pts[-1][-1:], points[p:p + verb]])
            p += verb
            second = np.hypot(*(ctrl[2:] - 2 * ctrl[1:-1] + ctrl[:-2]).T).max() if verb > 1 else 0
            n = max(1, math.ceil(math.sqrt(verb * (verb - 1) * second / (8 * tol))))
            t = np.arange(1, n + 1)[:, None] / n
            pts.append(sum(math.comb(verb, i) * t ** i * (1 - t) ** (verb - i) * ctrl[i]
                           for i in range(verb + 1)))
    if pts is not None:
        out.append((np.vstack(pts), closed))
    return out


def thin_band_bound(polylines, width: float, cap: str) -> float:
    """The most ink a hairline may carry: alpha x (each piece's major-axis extent
    plus the cap extensions at open ends), 1 px across."""
    extend = HAIRLINE_CAP_EXTENSION[cap]
    total = 0.0
    for points, closed in polylines:
        pts = _distinct(points)
        if closed:
            pts = np.vstack([pts, pts[:1]])
        d = np.abs(np.diff(pts, axis=0))
        total += float(np.maximum(d[:, 0], d[:, 1]).sum())
        if not closed:
            total += 2 * extend
    return hairline_alpha(width) * total
