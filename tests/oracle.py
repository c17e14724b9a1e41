"""The oracle's test inputs, and bezraster's flattening-tolerance sweep against it.

The oracle itself (exact area per pixel, numpy and shapely only) is
``bezraster.testing.oracle``; its names are re-exported here so that tests
can keep writing ``oracle.truth(...)``.  This module adds what only the
tests need: the glyph, blob and circle cases, bezraster's and Skia's
coverage of them, and (``python tests/oracle.py``, with this checkout
installed or ``PYTHONPATH=.``) the error of bezraster as a function of the
flattening tolerance, from which ``bezraster.flatten.DEFAULT_TOLERANCE`` is
chosen.
"""

from __future__ import annotations

import math
import os

import numpy as np
import shapely

from bezraster.testing.oracle import (  # noqa: F401  (re-exported for the tests)
    CLOSE, CUBIC, EDGE_EPS, FLAT_TOL, LINE, MODEL_EPS, MOVE, QUAD, Case, Truth,
    bezier_points, error_stats, exact_coverage, faces_and_windings, fill_rule_keeps,
    path_rings, pieces_for, polygon_areas, rings_truth, truth, winding_numbers)

FONT_PATH = os.path.join(os.path.dirname(__file__), os.pardir, "bezraster", "data",
                         "DejaVuSans-subset.ttf")


# ----------------------------------------------------------------- inputs

class _ArrayPen:
    """fontTools pen recording a glyph into bezraster.path arrays.

    Built on fontTools' BasePen, which splits TrueType's implied on-curve
    points into plain quadratic segments.  Points are mapped by
    (x, y) -> (ox + s x, oy - s y): font units (y up) to pixels (y down).
    """

    def __new__(cls, *args, **kwargs):
        from fontTools.pens.basePen import BasePen

        class Pen(BasePen):
            def __init__(self, glyphset, scale, ox, oy, verbs, coords):
                super().__init__(glyphset)
                self.s, self.ox, self.oy = scale, ox, oy
                self.verbs, self.coords = verbs, coords

            def _put(self, verb, *pts):
                self.verbs.append(verb)
                for x, y in pts:
                    self.coords.append((self.ox + self.s * x, self.oy - self.s * y))

            def _moveTo(self, p):
                self._put(MOVE, p)

            def _lineTo(self, p):
                self._put(LINE, p)

            def _qCurveToOne(self, p1, p2):
                self._put(QUAD, p1, p2)

            def _curveToOne(self, p1, p2, p3):
                self._put(CUBIC, p1, p2, p3)

            def _closePath(self):
                self.verbs.append(CLOSE)

            _endPath = _closePath

        return Pen(*args, **kwargs)


def glyph_case(text: str, size: float, columns: int = 12, name: str | None = None) -> Case:
    """The glyphs of ``text`` at ``size`` px in a grid, at varied sub-pixel offsets."""
    from fontTools.ttLib import TTFont
    font = TTFont(FONT_PATH)
    glyphset, cmap = font.getGlyphSet(), font.getBestCmap()
    scale = size / font["head"].unitsPerEm
    cell = math.ceil(size * 1.25) + 2
    rows = math.ceil(len(text) / columns)
    verbs: list[int] = []
    coords: list[tuple[float, float]] = []
    for i, ch in enumerate(text):
        r, c = divmod(i, columns)
        # Origins at different fractions of a pixel (golden-ratio sequence).
        fx, fy = (i * 0.618034) % 1.0, (i * 0.381966 + 0.25) % 1.0
        ox, oy = 1 + c * cell + fx, 1 + r * cell + size * 0.95 + fy
        glyphset[cmap[ord(ch)]].draw(_ArrayPen(glyphset, scale, ox, oy, verbs, coords))
    return Case(name or f"glyphs {size:g}px", np.array(verbs, dtype=np.uint8),
                np.array(coords, dtype=np.float64).reshape(-1, 2),
                columns * cell + 2, rows * cell + 2)


def closed_spline(knots: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Closed Catmull-Rom spline through ``knots`` (k, 2), as cubic path arrays."""
    k = len(knots)
    prev, nxt, nxt2 = np.roll(knots, 1, 0), np.roll(knots, -1, 0), np.roll(knots, -2, 0)
    c1 = knots + (nxt - prev) / 6.0
    c2 = nxt - (nxt2 - knots) / 6.0
    pts = [knots[:1]]
    for i in range(k):
        pts.append(np.vstack([c1[i], c2[i], nxt[i]]))
    verbs = np.array([MOVE] + [CUBIC] * k + [CLOSE], dtype=np.uint8)
    return verbs, np.vstack(pts)


def random_blob(rng: np.random.Generator, center, radius: float, knots: int = 8):
    """A smooth closed spline around ``center`` that does not cross itself.

    Knots at sorted random angles and radii; a Catmull-Rom spline through
    close knots can still make a tiny loop, so such draws are rejected.
    """
    while True:
        ang = np.sort(rng.uniform(0, 2 * np.pi, knots))
        rad = radius * rng.uniform(0.45, 1.0, knots)
        verbs, points = closed_spline(np.column_stack([center[0] + rad * np.cos(ang),
                                                       center[1] + rad * np.sin(ang)]))
        if shapely.LinearRing(path_rings(verbs, points)[0]).is_simple:
            return verbs, points


def concat(parts) -> tuple[np.ndarray, np.ndarray]:
    """One path from several (verbs, points) pairs."""
    return (np.concatenate([v for v, _ in parts]).astype(np.uint8),
            np.vstack([p for _, p in parts]))


def shape_cases(seed: int = 20261213) -> list[Case]:
    """Random curved shapes: simple blobs, then self-intersecting ones under both rules."""
    rng = np.random.default_rng(seed)
    cases = []
    for i in range(3):
        blobs = [random_blob(rng, rng.uniform(40, 216, 2), rng.uniform(8, 60)) for _ in range(4)]
        for j, (v, p) in enumerate(blobs):  # one path per blob: blobs may overlap
            cases.append(Case(f"blob {i}.{j}", v, p, 256, 256))
    # A curved pentagram: knots every 144 degrees, so the spline crosses itself
    # five times and winds twice around the centre.
    ang = np.arange(5) * 4 * np.pi / 5 + 0.3
    star = closed_spline(np.column_stack([128.3 + 100 * np.cos(ang), 127.6 + 100 * np.sin(ang)]))
    # A random loop: knots at unsorted random angles, crossing itself many times.
    loop_knots = np.column_stack([rng.uniform(30, 226, 9), rng.uniform(30, 226, 9)])
    loop = closed_spline(loop_knots)
    # Two overlapping blobs in one path: the same way round the overlap winds
    # twice (filled under nonzero, a hole under evenodd); the second reversed,
    # it winds 0 (a hole under both rules).
    b1, b2 = random_blob(rng, (110, 120), 70), random_blob(rng, (150, 130), 70)
    same = concat([b1, b2])
    opposite = concat([b1, closed_spline(b2[1][0:-1:3][::-1].copy())])
    for rule in ("nonzero", "evenodd"):
        cases.append(Case(f"star {rule}", *star, 256, 256, rule))
        cases.append(Case(f"loop {rule}", *loop, 256, 256, rule))
        cases.append(Case(f"pair {rule}", *same, 256, 256, rule))
    cases.append(Case("pair reversed", *opposite, 256, 256, "nonzero"))
    return cases


#: Glyphs of the accuracy set: letters, digits and the shapes with the
#: tightest curves and most contours.
GLYPHS = "abegkmnosxyACGMOQRSW02345689@&g%?$"
GLYPH_SIZES = (9, 12, 16, 24, 32, 48, 64)


def glyph_cases() -> list[Case]:
    return [glyph_case(GLYPHS, s) for s in GLYPH_SIZES]


# -------------------------------------------------------------- renderers

def bezraster_coverage(case: Case, tolerance: float | None = None, eight_bit: bool = False):
    """bezraster's coverage: the float mask, or the alpha of black drawn on transparent."""
    import bezraster as br
    path = as_br_path(case.verbs, case.points)
    if not eight_bit:
        return br.coverage_mask(path, case.width, case.height, case.fill_rule, True, tolerance)
    canvas = br.Canvas(case.width, case.height)
    canvas.fill(path, (0.0, 0.0, 0.0, 1.0), fill_rule=case.fill_rule, tolerance=tolerance)
    return canvas.to_premultiplied()[..., 3] / 255.0


def skia_coverage(case: Case) -> np.ndarray:
    """Skia's coverage: alpha of opaque black drawn anti-aliased on transparent."""
    import skia

    from bezraster.interop.skia import skia_path
    surface = skia.Surface(case.width, case.height)
    canvas = surface.getCanvas()
    canvas.clear(skia.ColorTRANSPARENT)
    paint = skia.Paint(Color4f=skia.Color4f(0, 0, 0, 1), AntiAlias=True)
    canvas.drawPath(skia_path(case.verbs, case.points, case.fill_rule), paint)
    return surface.makeImageSnapshot().toarray()[..., 3] / 255.0


def as_br_path(verbs, points):
    """A bezraster.Path holding exactly these arrays."""
    from bezraster.path import Path
    return Path.from_arrays(verbs, points)


def circle_case(radii=(1.5, 2.5, 4, 6, 9, 13, 20, 30, 45, 64), name: str = "circles") -> Case:
    """Circles (four cubics each, as Path.circle) at sub-pixel centres: a convex set,
    where flattening loses area on every edge (no concave parts to cancel it)."""
    k = 4.0 / 3.0 * (math.sqrt(2.0) - 1.0)
    verbs, pts, x = [], [], 2.0
    for i, r in enumerate(radii):
        cx, cy = x + r + (i * 0.618034) % 1.0, 70 + (i * 0.381966) % 1.0
        x += 2 * r + 3
        verbs += [MOVE, CUBIC, CUBIC, CUBIC, CUBIC, CLOSE]
        pts += [(cx + r, cy), (cx + r, cy + k * r), (cx + k * r, cy + r), (cx, cy + r),
                (cx - k * r, cy + r), (cx - r, cy + k * r), (cx - r, cy),
                (cx - r, cy - k * r), (cx - k * r, cy - r), (cx, cy - r),
                (cx + k * r, cy - r), (cx + r, cy - k * r), (cx + r, cy)]
    return Case(name, np.array(verbs, dtype=np.uint8), np.array(pts, dtype=np.float64),
                math.ceil(x) + 2, 140)


def circle_perimeter(case: Case) -> float:
    """Total outline length of circle_case's circles (2 pi r each)."""
    pts = case.points.reshape(-1, 13, 2)
    return float(sum(2 * math.pi * (p[0, 0] - p[6, 0]) / 2 for p in pts))


# ------------------------------------------------------ tolerance sweep

SWEEP_TOLERANCES = (0.005, 0.01, 0.02, 0.05, 0.1, 0.25)


def flattened_vertices(case: Case, tolerance: float) -> int:
    """How many polygon vertices bezraster's fills make (a cost proxy)."""
    from bezraster.kernels.fill import fill_polylines
    verts, _ = fill_polylines(case.verbs, np.ascontiguousarray(case.points),
                              float(case.width), float(case.height), tolerance)
    return len(verts)


def tolerance_sweep(cases: list[Case], truths: list[Truth],
                    tolerances=SWEEP_TOLERANCES) -> list[dict]:
    """bezraster's error (pooled over the cases) at each tolerance.

    Also the area lost in total (sum of exact minus sum of bezraster's
    coverage, px^2), which for convex outlines is the systematic chord loss.
    """
    rows = []
    for tol in tolerances:
        row = {"tolerance": tol, "vertices": 0, "area_lost": 0.0}
        for eight_bit, suffix in ((False, ""), (True, "_8bit")):
            errs, worst = [], 0.0
            for case, t in zip(cases, truths):
                approx = bezraster_coverage(case, tol, eight_bit)
                edge = (t.exact > EDGE_EPS) & (t.exact < 1.0 - EDGE_EPS) & ~t.limited
                errs.append(((approx - t.exact) * 255.0)[edge])
                worst = max(worst, float(np.abs(approx - t.exact)[~t.limited].max() * 255.0))
                if not eight_bit:
                    row["area_lost"] += float(t.exact.sum() - approx.sum())
            err = np.concatenate(errs)
            row["mean" + suffix] = float(np.abs(err).mean())
            row["max" + suffix] = worst
            row["bias" + suffix] = float(err.mean())
        row["vertices"] = sum(flattened_vertices(c, tol) for c in cases)
        rows.append(row)
    return rows


def print_sweep(title: str, rows: list[dict], perimeter: float | None = None) -> None:
    print(title)
    head = f"{'tolerance':>9} {'mean':>7} {'max':>7} {'bias':>7} {'mean8':>7} {'max8':>7} {'vertices':>9}"
    print(head + ("  loss/len  loss/(len*tol)" if perimeter else ""))
    for r in rows:
        line = (f"{r['tolerance']:9.3f} {r['mean']:7.3f} {r['max']:7.3f} {r['bias']:7.3f}"
                f" {r['mean_8bit']:7.3f} {r['max_8bit']:7.3f} {r['vertices']:9d}")
        if perimeter:
            loss = r["area_lost"] / perimeter
            line += f"  {loss:8.5f}  {loss / r['tolerance']:8.3f}"
        print(line)


def main() -> None:
    import time
    t0 = time.perf_counter()
    cases = glyph_cases()
    truths = [truth(c) for c in cases]
    circles = circle_case()
    circle_truth = truth(circles)
    print(f"oracle: {len(cases)} glyph canvases ({len(GLYPHS)} glyphs at {GLYPH_SIZES} px)"
          f" and {len(circles.points) // 13} circles, {time.perf_counter() - t0:.1f} s")
    print("errors in 1/255: mean |err| and bias (mean signed err) over the outline's pixels,"
          " max over all pixels;\n'mean/max/bias' from coverage_mask (float),"
          " 'mean8/max8' from the alpha of black on transparent (8-bit)")
    print_sweep("\nglyph set, pooled over sizes:", tolerance_sweep(cases, truths))
    print_sweep(f"\ncircles r = 1.5..64 (convex; perimeter {circle_perimeter(circles):.1f} px);"
                " loss/len = area lost per px of outline:",
                tolerance_sweep([circles], [circle_truth]), circle_perimeter(circles))


if __name__ == "__main__":
    main()
